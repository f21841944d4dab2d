#include "atomic_file.hpp"

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <fcntl.h>
#include <fstream>
#include <mutex>
#include <thread>
#include <unistd.h>
#include <utility>
#include <vector>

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

// Append text to target and flush it; on any failure cut the file back to its old length,
// so it never ends in part of a row.
void append_and_sync(const fs::path& target, const std::string& text) {
    const int fd = ::open(target.c_str(), O_WRONLY | O_APPEND);
    if (fd < 0)
        throw WriteError("cannot open " + target.string() + " to append: " + std::strerror(errno));
    const off_t before = ::lseek(fd, 0, SEEK_END);
    std::size_t done = 0;
    int err = 0;
    while (done < text.size()) {
        const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0) {
            err = w < 0 ? errno : ENOSPC;
            break;
        }
        done += static_cast<std::size_t>(w);
    }
    if (!err && ::fdatasync(fd) != 0)
        err = errno;
    if (err && before >= 0)
        (void)!::ftruncate(fd, before);
    ::close(fd);
    if (err)
        throw WriteError("cannot append to " + target.string() +
                         " (disk full?): " + std::strerror(err));
}

void sync_and_rename(const fs::path& tmp, const fs::path& target) {
    sync_file(tmp);
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec)
        throw WriteError("cannot move " + tmp.string() + " to " + target.string() + ": " +
                         ec.message());
}
} // namespace

struct CommitQueue::Impl {
    std::mutex m;
    std::condition_variable changed;
    // A commit renames first to second; an append (first empty) adds text to second.
    struct Item {
        fs::path tmp, target;
        std::string text;
    };
    std::deque<Item> queue; // front: being done
    std::exception_ptr failure;
    bool stop = false;
    std::thread worker;

    bool queued(const fs::path& tmp) const {
        return std::any_of(queue.begin(), queue.end(),
                           [&](const Item& c) { return !c.tmp.empty() && c.tmp == tmp; });
    }
    void throw_failure(std::unique_lock<std::mutex>&) {
        if (failure)
            std::rethrow_exception(std::exchange(failure, nullptr));
    }
    void run() {
        std::unique_lock lock(m);
        for (;;) {
            changed.wait(lock, [&] { return stop || !queue.empty(); });
            if (queue.empty())
                return;
            // Appends to one target queued back to back go out as one write and flush.
            Item item = queue.front();
            std::size_t taken = 1;
            if (item.tmp.empty())
                while (taken < queue.size() && queue[taken].tmp.empty() &&
                       queue[taken].target == item.target)
                    item.text += queue[taken++].text;
            lock.unlock();
            std::exception_ptr err;
            try {
                if (item.tmp.empty())
                    append_and_sync(item.target, item.text);
                else
                    sync_and_rename(item.tmp, item.target);
            } catch (...) {
                err = std::current_exception();
            }
            lock.lock();
            if (err) {
                // Nothing after a file that could not be put in place may be: a run.pvd
                // must not list a frame that is not there.
                for (const Item& c : queue) {
                    std::error_code ec;
                    if (!c.tmp.empty())
                        fs::remove(c.tmp, ec);
                }
                queue.clear();
                if (!failure)
                    failure = err;
            } else {
                queue.erase(queue.begin(), queue.begin() + static_cast<std::ptrdiff_t>(taken));
            }
            changed.notify_all();
        }
    }
};

CommitQueue::CommitQueue() : impl_(std::make_unique<Impl>()) {
    impl_->worker = std::thread([this] { impl_->run(); });
}

CommitQueue::~CommitQueue() {
    {
        std::lock_guard lock(impl_->m);
        impl_->stop = true;
    }
    impl_->changed.notify_all();
    impl_->worker.join();
}

void CommitQueue::commit(const fs::path& tmp, const fs::path& target) {
    std::unique_lock lock(impl_->m);
    impl_->throw_failure(lock);
    impl_->queue.push_back({tmp, target, {}});
    impl_->changed.notify_all();
}

void CommitQueue::append(const fs::path& target, std::string text) {
    std::unique_lock lock(impl_->m);
    impl_->throw_failure(lock);
    impl_->queue.push_back({{}, target, std::move(text)});
    impl_->changed.notify_all();
}

void CommitQueue::wait_for(const fs::path& tmp) {
    std::unique_lock lock(impl_->m);
    impl_->changed.wait(lock, [&] { return !impl_->queued(tmp); });
}

void CommitQueue::wait() {
    std::unique_lock lock(impl_->m);
    impl_->changed.wait(lock, [&] { return impl_->queue.empty(); });
    impl_->throw_failure(lock);
}

namespace {
/// Produce the file with write() under a private temporary name and copy its bytes into
/// target, which is a device, a pipe or a socket (/dev/null, /dev/stdout): such a target is
/// written into, never renamed over (that would replace the device with a file).
void write_into_device(const fs::path& target, const std::function<void(const fs::path&)>& write) {
    std::string name = (fs::temp_directory_path() / "sedisph_XXXXXX").string();
    const int fd = ::mkstemp(name.data());
    if (fd < 0)
        throw WriteError("cannot create a temporary file for " + target.string() + ": " +
                         std::strerror(errno));
    ::close(fd);
    const fs::path tmp = name;
    try {
        write(tmp);
        std::ifstream in(tmp, std::ios::binary);
        std::ofstream out(target, std::ios::binary);
        if (!out)
            throw WriteError("cannot open " + target.string() + ": " + std::strerror(errno));
        out << in.rdbuf();
        out.flush();
        if (!out)
            throw WriteError("cannot write " + target.string() + ": " + std::strerror(errno));
    } catch (...) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    }
    std::error_code ec;
    fs::remove(tmp, ec);
}
} // namespace

void write_atomically(const fs::path& target_in, const std::function<void(const fs::path&)>& write,
                      CommitQueue* queue) {
    std::error_code sec;
    const fs::file_status st = fs::status(target_in, sec); // follows symbolic links
    if (!sec && fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st)) {
        write_into_device(target_in, write);
        return;
    }
    // A symbolic link to a file: replace the file it names, and keep the link.
    fs::path target = target_in;
    if (fs::is_symlink(fs::symlink_status(target_in, sec)) && fs::exists(st))
        target = fs::canonical(target_in, sec);
    if (sec)
        target = target_in;
    fs::path tmp = target;
    tmp += ".tmp";
    if (queue)
        queue->wait_for(tmp);
    try {
        write(tmp);
        if (!fs::exists(tmp))
            throw WriteError("writing " + target.string() + " produced no file");
        if (queue)
            queue->commit(tmp, target);
        else
            sync_and_rename(tmp, target);
    } catch (...) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    }
}

void write_text_atomically(const fs::path& target, const std::string& text, CommitQueue* queue) {
    write_atomically(
        target,
        [&](const fs::path& tmp) {
            std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
            if (!f)
                throw WriteError("cannot create " + tmp.string() + ": " + std::strerror(errno));
            f << text;
            f.flush();
            if (!f)
                throw WriteError("cannot write " + tmp.string() +
                                 " (disk full?): " + std::strerror(errno));
        },
        queue);
}

void write_all_atomically(const std::vector<PendingFile>& files) {
    std::vector<fs::path> tmps, backups(files.size());
    std::size_t renamed = 0;
    try {
        for (const PendingFile& f : files) {
            fs::path tmp = f.target;
            tmp += ".tmp";
            tmps.push_back(tmp);
            f.write(tmp);
            if (!fs::exists(tmp))
                throw WriteError("writing " + f.target.string() + " produced no file");
            sync_file(tmp);
        }
        for (; renamed < files.size(); ++renamed) {
            const fs::path& target = files[renamed].target;
            if (fs::exists(target)) {
                if (!fs::is_regular_file(target))
                    throw WriteError(target.string() + " exists and is not a file (a folder?)");
                fs::path old = target;
                old += ".tmp.old";
                fs::remove(old);
                std::error_code ec;
                fs::create_hard_link(target, old, ec);
                if (ec)
                    fs::copy_file(target, old);
                backups[renamed] = old;
            }
            std::error_code ec;
            fs::rename(tmps[renamed], target, ec);
            if (ec)
                throw WriteError("cannot move " + tmps[renamed].string() + " to " +
                                 target.string() + ": " + ec.message());
        }
    } catch (...) {
        std::error_code ec;
        for (std::size_t k = 0; k < renamed; ++k) // put the earlier versions back
            if (backups[k].empty())
                fs::remove(files[k].target, ec);
            else
                fs::rename(backups[k], files[k].target, ec);
        for (const fs::path& t : tmps)
            fs::remove(t, ec);
        for (const fs::path& b : backups)
            if (!b.empty())
                fs::remove(b, ec);
        throw; // a WriteError, or whatever a writer threw, unchanged
    }
    std::error_code ec;
    for (const fs::path& b : backups)
        if (!b.empty())
            fs::remove(b, ec);
}

} // namespace sedisph::io
