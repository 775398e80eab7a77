# Once hung: a suite glob that matches a character device (stdin), read as a scenario file.
scenarios: ["/dev/std?n"]
