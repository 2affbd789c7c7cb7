#pragma once
// RunApp: parses the command line of `braver` and runs the subcommand. Exit status: 0 success,
// 1 internal error, 2 bad arguments or input, 3 the simulated robot fell.
namespace braver {
int RunApp(int argc, char** argv);
}
