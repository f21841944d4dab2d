// Checkpoints: the whole state of a run in one binary file, RUN/checkpoint.bin, from which
// `sedisph resume RUN` continues bit for bit (docs/reliability.md).
//
// Layout (host byte order, little-endian on every supported machine):
//   magic "SEDICKPT" (8 bytes), u32 format version, u32 byte-order mark 0x01020304,
//   string git revision, u64 scene fingerprint (FNV-1a of the resolved scene without
//   time.end), string status, f64 time, i64 steps, u64 removed, f64 last dt, u32 last limit,
//   u64 particle count, u64 wall count, u32 first wall id, then every array of Particles
//   as (string name, u32 element size, raw bytes; the walls arrays hold one entry per wall
//   particle, format version 2 on), then the optional arrays, each empty or one entry per
//   particle, as (string name, u32 element size, u64 count, raw bytes; version 3 on: the
//   nonlocal fluidity), then the run schedule (next frame, next log, checkpoint
//   interval and index, the frame list, the log text, the dt-limit counters, wall/output seconds,
//   particle-steps), and last a u64 FNV-1a 64 checksum of every byte before it.
// Strings are u64 length + bytes. Written through io/atomic_file, so it is whole or absent.
#pragma once

#include "solver/particles.hpp"
#include "solver/simulation.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sedisph::io {

// 2: per-wall arrays; 3: optional per-particle arrays (fluidity). Version 2 is still read.
inline constexpr std::uint32_t checkpoint_format_version = 3;

/// A checkpoint that cannot be read: names the file and what is wrong.
struct CheckpointError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The run loop's own state: what an uninterrupted run would still know.
struct RunSchedule {
    long next_frame = 1; // index of the next output time (frame k at k * output_interval)
    long next_log = 1;
    double checkpoint_every = 0; // simulated seconds; 0: only at the end, fault, signal
    long next_checkpoint = 1;    // index of the next periodic checkpoint
    std::vector<std::pair<double, std::string>> frames; // (time, file) as in run.pvd
    std::string log;                                    // log.csv so far
    std::map<std::string, long> limit_counts;
    double wall_seconds = 0, output_seconds = 0, particle_steps = 0;
};

struct Checkpoint {
    std::string git_revision;
    std::uint64_t scene_fingerprint = 0;
    std::string status; // "running", "completed", "interrupted", "fault", "write_error"
    double time = 0;
    long steps = 0;
    std::uint64_t removed = 0;
    double last_dt = 0;
    std::uint32_t last_limit = 0;
    Particles particles;
    RunSchedule schedule;
};

/// The simulation's part of a checkpoint: clock, last step and every particle array (the
/// caller adds the run schedule). copy_particles = false leaves `particles` empty, for a
/// checkpoint written at once from the live state (write_checkpoint's 3-argument form).
Checkpoint capture_checkpoint(const Simulation& sim, std::string git_revision,
                              std::uint64_t scene_fingerprint, std::string status,
                              bool copy_particles = true);

/// FNV-1a 64 of a byte string.
std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h = 14695981039346656037ull);

std::string encode_checkpoint(const Checkpoint& c);
/// Throws CheckpointError (naming `name`) on a wrong magic, version, byte order,
/// checksum, truncation or inconsistent array.
Checkpoint decode_checkpoint(const std::string& bytes, const std::string& name);

/// Atomic write (temporary, fsync, rename), streamed; throws WriteError. The second form
/// takes the particle arrays from `particles` instead of c.particles (no copy of the state).
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c);
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c,
                      const Particles& particles);
Checkpoint read_checkpoint(const std::filesystem::path& file);

} // namespace sedisph::io
