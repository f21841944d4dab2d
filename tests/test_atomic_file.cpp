// Files written whole or not at all (io/atomic_file.hpp), and the commit queue that moves
// their flush and rename off the run's thread: commits land in order with their contents,
// no temporary is left, and after a failed commit nothing later is put in place and the
// failure is reported exactly once.
#include "io/atomic_file.hpp"

#include <catch2/catch.hpp>

#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace sedisph;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
    const fs::path d =
        fs::temp_directory_path() / ("sedisph_atomic_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}
std::string read(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream o;
    o << f.rdbuf();
    return o.str();
}
bool has_tmp(const fs::path& d) {
    for (const auto& e : fs::directory_iterator(d))
        if (e.path().extension() == ".tmp")
            return true;
    return false;
}
} // namespace

TEST_CASE("commit queue: files land whole, last write wins, no temporary left") {
    const fs::path d = fresh_dir("order");
    {
        io::CommitQueue q;
        // The same target rewritten 50 times (as run.pvd is after every frame) beside
        // 50 distinct files: every write must wait for its name's previous commit.
        for (int k = 0; k < 50; ++k) {
            io::write_text_atomically(d / ("f" + std::to_string(k)), std::to_string(k), &q);
            io::write_text_atomically(d / "list", "up to " + std::to_string(k), &q);
        }
        q.wait();
        for (int k = 0; k < 50; ++k)
            CHECK(read(d / ("f" + std::to_string(k))) == std::to_string(k));
        CHECK(read(d / "list") == "up to 49");
        CHECK_FALSE(has_tmp(d));
        CHECK_NOTHROW(q.wait());
    }
    fs::remove_all(d);
}

TEST_CASE("commit queue: after a failed commit nothing later lands, and the error is said once") {
    const fs::path d = fresh_dir("fail");
    {
        io::CommitQueue q;
        // A temporary that does not exist cannot be flushed: the commit fails on the
        // queue's thread, after the call returned.
        q.commit(d / "gone.tmp", d / "gone");
        int thrown = 0;
        std::string message;
        try {
            io::write_text_atomically(d / "after", "must not land", &q);
        } catch (const io::WriteError& e) {
            ++thrown;
            message = e.what();
        }
        try {
            q.wait();
        } catch (const io::WriteError& e) {
            ++thrown;
            message = e.what();
        }
        CHECK(thrown == 1);
        CHECK(message.find("gone.tmp") != std::string::npos);
        CHECK_FALSE(fs::exists(d / "gone"));
        CHECK_FALSE(fs::exists(d / "after"));
        CHECK_FALSE(has_tmp(d));
        CHECK_NOTHROW(q.wait());
        // The queue goes on working for what comes after.
        io::write_text_atomically(d / "later", "ok", &q);
        q.wait();
        CHECK(read(d / "later") == "ok");
    }
    fs::remove_all(d);
}

TEST_CASE("write_atomically without a queue: a failing writer leaves the target as it was") {
    const fs::path d = fresh_dir("sync");
    io::write_text_atomically(d / "t", "first");
    CHECK_THROWS_AS(io::write_atomically(d / "t",
                                         [](const fs::path& tmp) {
                                             std::ofstream(tmp) << "half";
                                             throw io::WriteError("disk full");
                                         }),
                    io::WriteError);
    CHECK(read(d / "t") == "first");
    CHECK_FALSE(has_tmp(d));
    fs::remove_all(d);
}

TEST_CASE("write_atomically into a pipe or through a symbolic link replaces neither") {
    // `sedisph-post ... -o /dev/null` (or /dev/stdout) renamed a file over the device. A
    // pipe stands in for the device here (a regression could then only spoil the test's
    // own folder); a link to a file keeps the link and gets the file replaced.
    const fs::path d = fresh_dir("device");
    const fs::path pipe = d / "pipe";
    REQUIRE(::mkfifo(pipe.c_str(), 0600) == 0);
    // The read end open first (non-blocking), so the writer's open does not wait and a
    // regression fails the test instead of hanging it.
    const int rd = ::open(pipe.c_str(), O_RDONLY | O_NONBLOCK);
    REQUIRE(rd >= 0);
    io::write_text_atomically(pipe, "a,b\n1,2\n");
    char buf[64] = {};
    const ssize_t n = ::read(rd, buf, sizeof buf);
    ::close(rd);
    CHECK(std::string(buf, n > 0 ? static_cast<std::size_t>(n) : 0) == "a,b\n1,2\n");
    CHECK(fs::is_fifo(fs::symlink_status(pipe)));
    CHECK_FALSE(has_tmp(d));

    const fs::path file = d / "real.csv", link = d / "link.csv";
    std::ofstream(file) << "old\n";
    fs::create_symlink("real.csv", link);
    io::write_text_atomically(link, "new\n");
    CHECK(fs::is_symlink(fs::symlink_status(link)));
    CHECK(read(file) == "new\n");
    CHECK_FALSE(has_tmp(d));
}

TEST_CASE("commit queue: appends land after the commit before them, in order, whole") {
    const fs::path d = fresh_dir("append");
    std::string expect = "header\n";
    {
        io::CommitQueue q;
        // As log.csv: written whole (queued: its rename happens on the queue's thread),
        // then one row appended per step, between other commits.
        io::write_text_atomically(d / "log", expect, &q);
        for (int k = 0; k < 300; ++k) {
            const std::string row = "row " + std::to_string(k) + "\n";
            q.append(d / "log", row);
            expect += row;
            if (k % 25 == 0)
                io::write_text_atomically(d / "list", std::to_string(k), &q);
        }
        q.wait();
        CHECK(read(d / "log") == expect);
        CHECK(read(d / "list") == "275");
        CHECK_FALSE(has_tmp(d));
        // Rewritten whole again (as on resume), then appended to.
        io::write_text_atomically(d / "log", "header\n", &q);
        q.append(d / "log", "again\n");
        q.wait();
        CHECK(read(d / "log") == "header\nagain\n");
    }
    fs::remove_all(d);
}

TEST_CASE("commit queue: a failed append cuts the file back to whole rows and stops the queue") {
    const fs::path d = fresh_dir("append_fail");
    io::write_text_atomically(d / "log", "header\n");
    // A file-size limit 10 bytes past the end: the 30-byte append is written in part,
    // then refused (EFBIG), as on a full disk. SIGXFSZ would end the process: ignored here.
    rlimit old{};
    REQUIRE(::getrlimit(RLIMIT_FSIZE, &old) == 0);
    const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim = old;
    lim.rlim_cur = fs::file_size(d / "log") + 10;
    REQUIRE(::setrlimit(RLIMIT_FSIZE, &lim) == 0);
    int thrown = 0;
    std::string message;
    {
        io::CommitQueue q;
        q.append(d / "log", std::string(29, 'x') + "\n");
        try {
            q.wait();
        } catch (const io::WriteError& e) {
            ++thrown;
            message = e.what();
        }
        ::setrlimit(RLIMIT_FSIZE, &old);
        // Nothing is accepted after the failure until it has been said (it was, above);
        // an append queued after a failing one is dropped with it. Whether the second
        // append is refused (the worker has failed already) or queued and dropped
        // depends on timing: either way the failure is said once, in this block.
        try {
            q.append(d / "missing_dir" / "log", "row\n");
            q.append(d / "log", "dropped\n");
            q.wait();
        } catch (const io::WriteError& e) {
            ++thrown;
            CHECK(std::string(e.what()).find("missing_dir") != std::string::npos);
        }
    }
    std::signal(SIGXFSZ, old_handler);
    CHECK(thrown == 2);
    CHECK(message.find("cannot append to") != std::string::npos);
    CHECK(read(d / "log") == "header\n");
    fs::remove_all(d);
}
