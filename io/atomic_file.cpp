#include "atomic_file.hpp"

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <fcntl.h>
#include <fstream>
#include <mutex>
#include <thread>
#include <unistd.h>
#include <utility>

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
    std::deque<std::pair<fs::path, fs::path>> queue; // front: being committed
    std::exception_ptr failure;
    bool stop = false;
    std::thread worker;

    bool queued(const fs::path& tmp) const {
        return std::any_of(queue.begin(), queue.end(),
                           [&](const auto& c) { return c.first == tmp; });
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
            const auto [tmp, target] = queue.front();
            lock.unlock();
            std::exception_ptr err;
            try {
                sync_and_rename(tmp, target);
            } catch (...) {
                err = std::current_exception();
            }
            lock.lock();
            if (err) {
                // Nothing after a file that could not be put in place may be: a run.pvd
                // must not list a frame that is not there.
                for (const auto& c : queue) {
                    std::error_code ec;
                    fs::remove(c.first, ec);
                }
                queue.clear();
                if (!failure)
                    failure = err;
            } else {
                queue.pop_front();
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
    impl_->queue.emplace_back(tmp, target);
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

void write_atomically(const fs::path& target, const std::function<void(const fs::path&)>& write,
                      CommitQueue* queue) {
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

} // namespace sedisph::io
