// Files written whole or not at all (io/atomic_file.hpp), and the commit queue that moves
// their flush and rename off the run's thread: commits land in order with their contents,
// no temporary is left, and after a failed commit nothing later is put in place and the
// failure is reported exactly once.
#include "io/atomic_file.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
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
