// libFuzzer target: the scene reader on arbitrary bytes. The input is written to a file
// (read_scene reads files, so locations name a real path), read, validated and built.
// Every rejection must be a SceneError; anything else (a crash, a sanitizer report, an
// uncaught exception, a hang or a huge allocation) is a bug. Built by scripts/fuzz.sh.
#include "io/scene_reader.hpp"

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path =
        "/tmp/sedisph_fuzz_scene_" + std::to_string(::getpid()) + ".toml";
    {
        std::ofstream f(path, std::ios::binary | std::ios::trunc);
        f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try {
        const sedisph::io::LoadedScene scene = sedisph::io::read_scene(path);
        const sedisph::BuiltScene built = sedisph::io::build_checked(scene);
        // The resolved scene of anything accepted must be accepted again.
        const std::string resolved = sedisph::io::resolved_toml(scene.spec, "fuzz");
        {
            std::ofstream f(path, std::ios::binary | std::ios::trunc);
            f << resolved;
        }
        (void)sedisph::io::read_scene(path);
        (void)built;
    } catch (const sedisph::io::SceneError&) {
    }
    return 0;
}
