// The `braver` command-line program; all logic is in apps/app.cc (tested in tests/apps).
#include "apps/app.h"

int main(int argc, char** argv) { return braver::RunApp(argc, argv); }
