#include "checkpoint.hpp"

#include "atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <type_traits>

namespace sedisph::io {

namespace fs = std::filesystem;

namespace {

constexpr char magic[8] = {'S', 'E', 'D', 'I', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t byte_order_mark = 0x01020304u;

// Every array of Particles is listed here: f(name, array, per_wall), per_wall for the
// walls arrays (one entry per wall particle). If Particles gains an array, a byte count
// below no longer matches and this fails to compile: add the array to both lists.
static_assert(Particles::bytes_per_particle() ==
                  7 * sizeof(real) + sizeof(Kind) + sizeof(std::uint8_t) + sizeof(std::uint32_t),
              "Particles changed: update the checkpoint's array list (io/checkpoint.cpp)");
static_assert(Particles::bytes_per_wall() ==
                  6 * sizeof(real) + sizeof(std::uint8_t) + sizeof(std::int16_t),
              "Particles::Walls changed: update the checkpoint's array list (io/checkpoint.cpp)");

template <class F> void for_each_array(Particles& P, F&& f) {
    f("x", P.x, false);
    f("y", P.y, false);
    f("vx", P.vx, false);
    f("vy", P.vy, false);
    f("rho", P.rho, false);
    f("p", P.p, false);
    f("m", P.m, false);
    f("kind", P.kind, false);
    f("phase", P.phase, false);
    f("id", P.id, false);
    f("nx", P.walls.nx, true);
    f("ny", P.walls.ny, true);
    f("x_ref", P.walls.x_ref, true);
    f("y_ref", P.walls.y_ref, true);
    f("eps_z", P.walls.eps_z, true);
    f("wall_dist", P.walls.wall_dist, true);
    f("free_slip", P.walls.free_slip, true);
    f("motion", P.walls.motion, true);
}

/// Arrays that are either empty or one entry per particle (format version 3 on): stored
/// as (string name, u32 element size, u64 count, raw bytes).
template <class F> void for_each_optional_array(Particles& P, F&& f) {
    f("fluidity", P.fluidity);
}

/// Appends to `out`, or streams to a file (no second copy of the state in memory: at 1M
/// particles that copy was 113 MB); either way it keeps the FNV-1a checksum of what it wrote.
class Writer {
  public:
    explicit Writer(std::ostream* sink = nullptr) : sink_(sink) {}
    template <class T> void pod(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        raw(&v, sizeof v);
    }
    void raw(const void* p, std::size_t n) {
        if (n == 0) // an empty array's data() may be null
            return;
        hash_ = fnv1a64(p, n, hash_);
        if (sink_)
            sink_->write(static_cast<const char*>(p), static_cast<std::streamsize>(n));
        else
            out.append(static_cast<const char*>(p), n);
    }
    void str(const std::string& s) {
        pod(static_cast<std::uint64_t>(s.size()));
        raw(s.data(), s.size());
    }
    /// The checksum of everything written so far, then the checksum itself.
    void finish() {
        const std::uint64_t sum = hash_;
        pod(sum);
    }
    std::string out;

  private:
    std::ostream* sink_;
    std::uint64_t hash_ = 14695981039346656037ull;
};

class Reader {
  public:
    Reader(const std::string& bytes, std::size_t end, const std::string& name)
        : b_(bytes), end_(end), name_(name) {}
    template <class T> T pod() {
        static_assert(std::is_trivially_copyable_v<T>);
        T v;
        raw(&v, sizeof v);
        return v;
    }
    void raw(void* p, std::size_t n) {
        if (n > end_ - pos_)
            fail("truncated");
        if (n == 0) // an empty array's data() may be null, which memcpy may not take
            return;
        std::memcpy(p, b_.data() + pos_, n);
        pos_ += n;
    }
    std::string str() {
        const auto n = pod<std::uint64_t>();
        if (n > end_ - pos_)
            fail("truncated string");
        std::string s(b_.data() + pos_, static_cast<std::size_t>(n));
        pos_ += static_cast<std::size_t>(n);
        return s;
    }
    std::size_t left() const { return end_ - pos_; }
    [[noreturn]] void fail(const std::string& what) const {
        throw CheckpointError(name_ + ": not a valid checkpoint: " + what + " (at byte " +
                              std::to_string(pos_) + ")");
    }

  private:
    const std::string& b_;
    std::size_t pos_ = 0, end_;
    const std::string& name_;
};

} // namespace

std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}

namespace {
/// Everything but the trailing checksum; the particle arrays from `P` (c.particles of a
/// captured checkpoint, or the live state when the run saves without a copy).
void encode(Writer& w, const Checkpoint& c, const Particles& P) {
    w.raw(magic, sizeof magic);
    w.pod(checkpoint_format_version);
    w.pod(byte_order_mark);
    w.str(c.git_revision);
    w.pod(c.scene_fingerprint);
    w.str(c.status);
    w.pod(c.time);
    w.pod(static_cast<std::int64_t>(c.steps));
    w.pod(c.removed);
    w.pod(c.last_dt);
    w.pod(c.last_limit);
    const std::uint64_t n = P.size();
    w.pod(n);
    w.pod(static_cast<std::uint64_t>(P.walls.size()));
    w.pod(P.wall_id0);
    for_each_array(const_cast<Particles&>(P), [&](const char* name, auto& a, bool) {
        using T = typename std::decay_t<decltype(a)>::value_type;
        w.str(name);
        w.pod(static_cast<std::uint32_t>(sizeof(T)));
        w.raw(a.data(), a.size() * sizeof(T));
    });
    for_each_optional_array(const_cast<Particles&>(P), [&](const char* name, auto& a) {
        using T = typename std::decay_t<decltype(a)>::value_type;
        w.str(name);
        w.pod(static_cast<std::uint32_t>(sizeof(T)));
        w.pod(static_cast<std::uint64_t>(a.size()));
        w.raw(a.data(), a.size() * sizeof(T));
    });
    const RunSchedule& s = c.schedule;
    w.pod(static_cast<std::int64_t>(s.next_frame));
    w.pod(static_cast<std::int64_t>(s.next_log));
    w.pod(s.checkpoint_every);
    w.pod(static_cast<std::int64_t>(s.next_checkpoint));
    w.pod(static_cast<std::uint64_t>(s.frames.size()));
    for (const auto& [t, f] : s.frames) {
        w.pod(t);
        w.str(f);
    }
    w.str(s.log);
    w.pod(static_cast<std::uint64_t>(s.limit_counts.size()));
    for (const auto& [k, v] : s.limit_counts) {
        w.str(k);
        w.pod(static_cast<std::int64_t>(v));
    }
    w.pod(s.wall_seconds);
    w.pod(s.output_seconds);
    w.pod(s.particle_steps);
}
} // namespace

std::string encode_checkpoint(const Checkpoint& c) {
    Writer w;
    encode(w, c, c.particles);
    w.finish();
    return std::move(w.out);
}

Checkpoint decode_checkpoint(const std::string& bytes, const std::string& name) {
    if (bytes.size() < sizeof magic + 16 || std::memcmp(bytes.data(), magic, sizeof magic) != 0)
        throw CheckpointError(name + ": not a SediSPH checkpoint (no SEDICKPT magic)");
    const std::size_t body = bytes.size() - sizeof(std::uint64_t);
    Reader r(bytes, body, name);
    char m[8];
    r.raw(m, sizeof m);
    const auto version = r.pod<std::uint32_t>();
    if (version != checkpoint_format_version && version != 2) // 2: no optional arrays
        throw CheckpointError(name + ": checkpoint format version " + std::to_string(version) +
                              ", this sedisph reads version " +
                              std::to_string(checkpoint_format_version));
    if (r.pod<std::uint32_t>() != byte_order_mark)
        throw CheckpointError(name + ": checkpoint written on a machine of another byte order");
    std::uint64_t stored;
    std::memcpy(&stored, bytes.data() + body, sizeof stored);
    if (stored != fnv1a64(bytes.data(), body))
        throw CheckpointError(name + ": checksum mismatch: the checkpoint is corrupt or was "
                                     "modified");
    Checkpoint c;
    c.git_revision = r.str();
    c.scene_fingerprint = r.pod<std::uint64_t>();
    c.status = r.str();
    c.time = r.pod<double>();
    c.steps = static_cast<long>(r.pod<std::int64_t>());
    c.removed = r.pod<std::uint64_t>();
    c.last_dt = r.pod<double>();
    c.last_limit = r.pod<std::uint32_t>();
    const auto n = r.pod<std::uint64_t>();
    if (n > r.left())
        r.fail("particle count " + std::to_string(n) + " larger than the file");
    const auto n_wall = r.pod<std::uint64_t>();
    if (n_wall > n)
        r.fail("wall count " + std::to_string(n_wall) + " larger than the particle count");
    c.particles.wall_id0 = r.pod<std::uint32_t>();
    // One stored array: its name and element size, then (optional arrays: its u64 count,
    // 0 or n) its bytes.
    auto read_array = [&](const char* expect, auto& a, const std::uint64_t* fixed_len) {
        using T = typename std::decay_t<decltype(a)>::value_type;
        if (r.str() != expect)
            r.fail(std::string("expected array ") + expect);
        if (r.pod<std::uint32_t>() != sizeof(T))
            r.fail(std::string("wrong element size of array ") + expect);
        std::uint64_t len = 0;
        if (fixed_len) {
            len = *fixed_len;
        } else {
            len = r.pod<std::uint64_t>();
            if (len != 0 && len != n)
                r.fail(std::string("array ") + expect + " has " + std::to_string(len) +
                       " entries, not 0 or the particle count");
        }
        if (len > r.left() / sizeof(T))
            r.fail(std::string("truncated array ") + expect);
        a.resize(static_cast<std::size_t>(len));
        r.raw(a.data(), a.size() * sizeof(T));
    };
    for_each_array(c.particles, [&](const char* expect, auto& a, bool per_wall) {
        read_array(expect, a, per_wall ? &n_wall : &n);
    });
    if (version >= 3)
        for_each_optional_array(
            c.particles, [&](const char* expect, auto& a) { read_array(expect, a, nullptr); });
    RunSchedule& s = c.schedule;
    s.next_frame = static_cast<long>(r.pod<std::int64_t>());
    s.next_log = static_cast<long>(r.pod<std::int64_t>());
    s.checkpoint_every = r.pod<double>();
    s.next_checkpoint = static_cast<long>(r.pod<std::int64_t>());
    const auto nf = r.pod<std::uint64_t>();
    if (nf > r.left())
        r.fail("frame count larger than the file");
    for (std::uint64_t k = 0; k < nf; ++k) {
        const double t = r.pod<double>();
        s.frames.emplace_back(t, r.str());
    }
    s.log = r.str();
    const auto nl = r.pod<std::uint64_t>();
    if (nl > r.left())
        r.fail("counter count larger than the file");
    for (std::uint64_t k = 0; k < nl; ++k) {
        std::string key = r.str();
        s.limit_counts[key] = static_cast<long>(r.pod<std::int64_t>());
    }
    s.wall_seconds = r.pod<double>();
    s.output_seconds = r.pod<double>();
    s.particle_steps = r.pod<double>();
    if (r.left() != 0)
        r.fail("trailing bytes");
    return c;
}

void write_checkpoint(const fs::path& file, const Checkpoint& c) {
    write_checkpoint(file, c, c.particles);
}

void write_checkpoint(const fs::path& file, const Checkpoint& c, const Particles& particles) {
    write_atomically(file, [&](const fs::path& tmp) {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f)
            throw WriteError("cannot create " + tmp.string() + ": " + std::strerror(errno));
        Writer w(&f);
        encode(w, c, particles);
        w.finish();
        f.flush();
        if (!f)
            throw WriteError("cannot write " + tmp.string() +
                             " (disk full?): " + std::strerror(errno));
    });
}

Checkpoint read_checkpoint(const fs::path& file) {
    std::ifstream f(file, std::ios::binary);
    if (!f)
        throw CheckpointError(file.string() + ": cannot open checkpoint: " + std::strerror(errno));
    const std::string bytes((std::istreambuf_iterator<char>(f)), {});
    if (f.bad())
        throw CheckpointError(file.string() + ": cannot read checkpoint");
    return decode_checkpoint(bytes, file.string());
}

Checkpoint capture_checkpoint(const Simulation& sim, std::string git_revision,
                              std::uint64_t scene_fingerprint, std::string status,
                              bool copy_particles) {
    Checkpoint c;
    c.git_revision = std::move(git_revision);
    c.scene_fingerprint = scene_fingerprint;
    c.status = std::move(status);
    c.time = sim.time();
    c.steps = sim.steps();
    c.removed = sim.removed();
    c.last_dt = sim.last_dt();
    c.last_limit = static_cast<std::uint32_t>(sim.last_limit());
    if (copy_particles)
        c.particles = sim.particles();
    return c;
}

} // namespace sedisph::io
