# Once overflowed the stack: an alias inside the node it names makes a cycle (check_keys
# stops at 64 levels).
name: loop
a: &a [x, *a]
