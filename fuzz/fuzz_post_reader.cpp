// libFuzzer target: sedisph-post's run reader (postprocess/run_reader.hpp) on arbitrary
// bytes, as a frame (.vtu, read by VTK then validated by read_frame) or, when the first
// byte is odd, as a run.pvd (parsed by open_run; listed frames that exist are read too).
// Every rejection must be a PostError. Built by scripts/fuzz.sh.
#include "postprocess/run_reader.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const fs::path dir = "/tmp/sedisph_fuzz_post_" + std::to_string(::getpid());
    static const bool made = fs::create_directories(dir / "frames") || true;
    (void)made;
    const bool pvd = size > 0 && (data[0] & 1);
    const fs::path file = pvd ? dir / "run.pvd" : dir / "frames" / "particles_000000.vtu";
    {
        std::ofstream f(file, std::ios::binary | std::ios::trunc);
        f.write(reinterpret_cast<const char*>(data) + (size > 0 ? 1 : 0),
                static_cast<std::streamsize>(size > 0 ? size - 1 : 0));
    }
    try {
        if (pvd) {
            const sedisph::post::Run run = sedisph::post::open_run(dir);
            if (!run.frames.empty())
                (void)sedisph::post::nearest_frame(run, 0.5);
        } else {
            const sedisph::post::Frame fr = sedisph::post::read_frame(file);
            for (std::size_t i = 0; i < fr.size(); ++i)
                (void)fr.volume(i);
        }
    } catch (const sedisph::post::PostError&) {
    }
    return 0;
}
