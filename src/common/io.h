// Every input file is read and every output file written here, so the limits and checks below
// hold for all of them (docs/architecture.md "Input and output").
//
// Files are written atomically (temporary file, then rename), so an interrupted run never
// leaves a half-written output behind; every write, flush, close and rename is checked.
#pragma once

#include <cstddef>
#include <string>

namespace hrisim {

// Inputs larger than this are refused: the largest real input (a world with its templates) is
// a few hundred kB, and reading /dev/zero or a huge file by mistake must not exhaust memory.
inline constexpr std::size_t kMaxInputFileBytes = 64u << 20;

// The whole file. Throws ConfigError "PATH: cannot read WHAT: reason" when it is missing, not a
// regular file (a directory, a FIFO, a device), larger than kMaxInputFileBytes or unreadable:
// the one reader of input files.
std::string ReadFile(const std::string& path, const std::string& what = "file");
enum class PathKind { kRegularFile, kDirectory };
// "" when `path` is a `want`; else why not, in ReadFile's words: the system's reason ("No such
// file or directory"), "it is a directory", "it is not a directory", "not a regular file (a
// device, FIFO or socket)". For paths handed on rather than read (a plugin, a working directory).
std::string PathKindProblem(const std::string& path, PathKind want);
// Throws std::runtime_error naming the path and the system's reason (e.g. "No space left on
// device") when the file cannot be written completely; the final name is then untouched.
void WriteFileAtomic(const std::string& path, const std::string& content);
// Creates the directory and its parents; throws naming the path on failure.
void MakeDirectories(const std::string& path);

}  // namespace hrisim
