# Hangs: a suite glob that matches a character device (stdin) is read as a scenario file.
scenarios: ["/dev/std?n"]
