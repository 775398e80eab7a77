// tools/main.cpp for the plan fuzz target: its main() becomes bevsim_cli_main() (unused:
// libFuzzer owns main()), and the target calls the real CLI's run_main() once per input.
#define main bevsim_cli_main
#include "tools/main.cpp"
