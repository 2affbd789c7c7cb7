#pragma once
// Output folders and files of the command-line program: created on demand, checked writable up
// front so that a run does not compute for minutes and then fail to save.
#include <string>

namespace braver {

// Creates `dir` (and parents) and checks that a file can be written in it; InputError otherwise.
void PrepareOutputFolder(const std::string& dir);
// Checks that `path` can be written (its folder exists and is writable); InputError otherwise.
void CheckWritableFile(const std::string& path);

}  // namespace braver
