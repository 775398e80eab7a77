// tools/main.cpp for the plan fuzz target: its main() becomes bevsim_cli_main(), so that the
// target calls the real CLI once per input (libFuzzer owns main()).
#define main bevsim_cli_main
#include "tools/main.cpp"
