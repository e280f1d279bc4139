#pragma once
// Writing result files without leaving half-written ones: every file goes to a temporary
// name in the same folder and is renamed into place once complete.
#include <string>

namespace gts {

// Writes `text` to `path` atomically (temp file + rename). Throws InputError naming the
// path when the folder does not exist or is not writable.
void write_file_atomic(const std::string& path, const std::string& text);

// Creates `dir` and its parents (no error when it exists). Throws InputError naming the
// path when it cannot (e.g. a file of that name is in the way).
void make_dirs(const std::string& dir);

// Reads a whole file; throws InputError "<what> <path>: cannot open" when it cannot.
std::string read_text_file(const std::string& path, const std::string& what = "file");

// `name` resolved against `base_dir` unless it is absolute.
std::string resolve_path(const std::string& base_dir, const std::string& name);

}  // namespace gts
