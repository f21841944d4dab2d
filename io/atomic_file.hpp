// Files written whole or not at all: write to a temporary name beside the target, flush
// it to disk, then rename over the target (rename is atomic on POSIX file systems).
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace sedisph::io {

/// Thrown when a file cannot be written; names the file and the reason.
struct WriteError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Call write(tmp_path) to produce the file, then move it into place. On any failure
/// the temporary is removed, the target is left as it was, and WriteError is thrown.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write);

/// The same for a text.
void write_text_atomically(const std::filesystem::path& target, const std::string& text);

} // namespace sedisph::io
