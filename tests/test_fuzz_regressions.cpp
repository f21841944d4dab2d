// Inputs that scripts/fuzz.sh found to crash a reader (or hit undefined behaviour), kept
// under tests/fuzz_regressions/: each must now be read, or rejected with a located error.
#include "io/scene_reader.hpp"
#include "postprocess/run_reader.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace sedisph;
namespace fs = std::filesystem;

#ifndef SEDISPH_SOURCE_DIR
#error "SEDISPH_SOURCE_DIR must be defined"
#endif

namespace {
const fs::path dir = fs::path(SEDISPH_SOURCE_DIR) / "tests" / "fuzz_regressions" / "scene";

io::SceneError scene_error(const fs::path& file, const std::vector<std::string>& sets = {}) {
    try {
        io::build_checked(io::read_scene(file.string(), sets));
    } catch (const io::SceneError& e) {
        return e;
    }
    FAIL("no SceneError for " << file);
    throw;
}
} // namespace

TEST_CASE("fuzz regressions: every scene input is read or rejected with a SceneError", "[fuzz]") {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        INFO(e.path().string());
        ++n;
        try {
            io::build_checked(io::read_scene(e.path().string()));
        } catch (const io::SceneError& err) {
            CHECK(err.where.line >= 1);
        }
    }
    CHECK(n >= 2);
}

TEST_CASE("fuzz regressions: non-ASCII outside strings is a located syntax error, not UB",
          "[fuzz]") {
    // toml++ 3.3 reaches __builtin_unreachable for U+00A1-U+0499 where it expects
    // whitespace; the reader now reports such a character before toml++ sees it.
    const io::SceneError a = scene_error(dir / "toml_unreachable_u01a2.toml");
    CHECK(a.key == "(syntax)");
    CHECK(a.where.line == 4);
    CHECK(a.where.column == 19);
    CHECK(a.message.find("non-ASCII") != std::string::npos);
    // After a line-ending backslash in a multi-line string (toml++ trims that whitespace).
    const io::SceneError b = scene_error(dir / "toml_line_continuation_non_ascii.toml");
    CHECK(b.key == "(syntax)");
    CHECK(b.where.line == 3);
    // Inside strings and comments non-ASCII text is fine, and a --set bare word is a string.
    const fs::path good = fs::path(SEDISPH_SOURCE_DIR) / "cases" / "hydrostatic" / "scene.toml";
    const io::LoadedScene s = io::read_scene(good.string(), {"scene.name=\xc6\xa2t\xc3\xa9"});
    CHECK(s.spec.name == "\xc6\xa2t\xc3\xa9");
}

// Tagged [huge-alloc]: one input makes VTK ask for a 6e18-byte buffer, which the
// ordinary allocator answers with std::bad_alloc (turned into a PostError) but
// AddressSanitizer's allocator aborts on; scripts/test.sh leaves this case out of the
// sanitizer run, the Release run keeps it.
TEST_CASE("fuzz regressions: every post-reader input is read or rejected with a PostError",
          "[fuzz][huge-alloc]") {
    // Each file is the fuzzer's input: a mode byte (even: a .vtu frame, odd: a run.pvd)
    // and the file's bytes (fuzz/fuzz_post_reader.cpp).
    const fs::path in = fs::path(SEDISPH_SOURCE_DIR) / "tests" / "fuzz_regressions" / "post";
    const fs::path work = fs::temp_directory_path() / "sedisph_fuzz_regressions_post";
    fs::create_directories(work / "frames");
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(in)) {
        INFO(e.path().string());
        std::ifstream f(e.path(), std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(f)), {});
        REQUIRE(!bytes.empty());
        const bool pvd = static_cast<unsigned char>(bytes[0]) & 1;
        const fs::path file = pvd ? work / "run.pvd" : work / "frames" / "particles_000000.vtu";
        std::ofstream(file, std::ios::binary) << bytes.substr(1);
        ++n;
        try {
            if (pvd)
                post::open_run(work);
            else
                post::read_frame(file);
        } catch (const post::PostError& err) {
            CHECK(std::string(err.what()).find(file.filename().string()) != std::string::npos);
        }
    }
    fs::remove_all(work);
    CHECK(n >= 1);
}
