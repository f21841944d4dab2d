#include "atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <unistd.h>

namespace sedisph::io {

namespace fs = std::filesystem;

namespace {
void sync_file(const fs::path& p) {
    const int fd = ::open(p.c_str(), O_RDONLY);
    if (fd < 0)
        throw WriteError("cannot reopen " + p.string() + ": " + std::strerror(errno));
    const int rc = ::fsync(fd);
    const int err = errno;
    ::close(fd);
    if (rc != 0)
        throw WriteError("cannot flush " + p.string() + " to disk: " + std::strerror(err));
}
} // namespace

void write_atomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
    fs::path tmp = target;
    tmp += ".tmp";
    try {
        write(tmp);
        if (!fs::exists(tmp))
            throw WriteError("writing " + target.string() + " produced no file");
        sync_file(tmp);
        std::error_code ec;
        fs::rename(tmp, target, ec);
        if (ec)
            throw WriteError("cannot move " + tmp.string() + " to " + target.string() + ": " +
                             ec.message());
    } catch (...) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    }
}

void write_text_atomically(const fs::path& target, const std::string& text) {
    write_atomically(target, [&](const fs::path& tmp) {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f)
            throw WriteError("cannot create " + tmp.string() + ": " + std::strerror(errno));
        f << text;
        f.flush();
        if (!f)
            throw WriteError("cannot write " + tmp.string() +
                             " (disk full?): " + std::strerror(errno));
    });
}

} // namespace sedisph::io
