#pragma once
// Writing result files so that no half-written file ever looks complete:
// the content goes to a temporary file beside the target, every write is
// checked (a full disk, /dev/full, a read-only folder), and only a complete
// file is renamed over the target. Errors are OutputError naming the file.
#include <functional>
#include <iosfwd>
#include <string>

namespace landergait {

/// Writes `path` from `write`. A target that exists and is not a regular
/// file (a device such as /dev/stdout, a pipe) is written directly, with
/// the same checks. On any failure the temporary file is removed and the
/// target is left as it was.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace landergait
