#include "scene_reader.hpp"

#include "solver/registry.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

namespace sedisph::io {

namespace {
/// "file:line:column: key: message", the form of every error and warning of a scene.
std::string located(const SourceLocation& where, const std::string& key,
                    const std::string& message) {
    return where.file + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) +
           ": " + key + ": " + message;
}
} // namespace

SceneError::SceneError(SourceLocation where_, std::string key_, std::string message_)
    : std::runtime_error(located(where_, key_, message_)), where(std::move(where_)),
      key(std::move(key_)), message(std::move(message_)) {}

std::vector<std::string> output_field_names(bool non_newtonian, bool multiphase, bool nonlocal) {
    std::vector<std::string> names{"velocity", "pressure", "density", "mass",
                                   "phase",    "kind",     "id"};
    if (non_newtonian || multiphase)
        for (const char* f : {"viscosity", "strain_rate", "yield_stress", "yielded"})
            names.emplace_back(f);
    if (multiphase)
        names.emplace_back("concentration");
    if (nonlocal)
        names.emplace_back("fluidity");
    return names;
}

namespace {

SourceLocation location_of(const toml::source_region& r, const std::string& fallback) {
    SourceLocation l;
    l.file = r.path ? *r.path : fallback;
    l.line = static_cast<int>(r.begin.line);
    l.column = static_cast<int>(r.begin.column);
    return l;
}

/// The first pair of edges (i, j), i < j, of the closed polygon pts that touch or cross
/// without being neighbours; none for a simple polygon.
std::optional<std::pair<std::size_t, std::size_t>> first_crossing(const std::vector<Vec2>& pts) {
    const std::size_t n = pts.size();
    auto orient = [](Vec2 a, Vec2 b, Vec2 c) {
        const double v =
            (double(b.x) - a.x) * (double(c.y) - a.y) - (double(b.y) - a.y) * (double(c.x) - a.x);
        return (v > 0) - (v < 0);
    };
    auto on_segment = [](Vec2 a, Vec2 b, Vec2 c) { // c collinear with a-b: within its box?
        return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) &&
               std::min(a.y, b.y) <= c.y && c.y <= std::max(a.y, b.y);
    };
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1)
                continue; // the last edge closes onto the first: neighbours
            const Vec2 a = pts[i], b = pts[(i + 1) % n], c = pts[j], d = pts[(j + 1) % n];
            const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a),
                      o4 = orient(c, d, b);
            if ((o1 != o2 && o3 != o4) || (o1 == 0 && on_segment(a, b, c)) ||
                (o2 == 0 && on_segment(a, b, d)) || (o3 == 0 && on_segment(c, d, a)) ||
                (o4 == 0 && on_segment(c, d, b)))
                return std::pair{i, j};
        }
    return std::nullopt;
}

std::string type_name(const toml::node& n) {
    switch (n.type()) {
    case toml::node_type::table:
        return "a table";
    case toml::node_type::array:
        return "an array";
    case toml::node_type::string:
        return "a string";
    case toml::node_type::integer:
        return "an integer";
    case toml::node_type::floating_point:
        return "a number";
    case toml::node_type::boolean:
        return "a boolean";
    default:
        return "a date/time";
    }
}

template <class Table> std::string valid_names(const Table& t) {
    std::string s;
    for (const auto& e : t)
        s += (s.empty() ? "" : ", ") + std::string("\"") + std::string(e.name) + "\"";
    return s;
}

/// One table of the scene, with the keys it has handed out, so that leftovers (unknown
/// keys) can be reported.
/// Key paths set on the command line (--set), with the argument that set them, so that
/// their errors point at the argument instead of the file.
thread_local const std::map<std::string, std::string>* g_overridden = nullptr;

class Section {
  public:
    Section(const toml::table* t, std::string path, const std::string* file)
        : t_(t), path_(std::move(path)), file_(file) {}

    bool present() const { return t_ != nullptr; }
    const std::string& path() const { return path_; }
    std::string key_path(std::string_view k) const {
        return path_.empty() ? std::string(k) : path_ + "." + std::string(k);
    }
    SourceLocation where() const {
        return t_ ? location_of(t_->source(), *file_) : SourceLocation{*file_, 1, 1};
    }
    /// The --set argument that set key k, or that created k's table on the way to one of
    /// its keys (--set foo.bar=1 creates [foo]); nullptr if k comes from the file.
    const std::string* override_of(std::string_view k) const {
        if (!g_overridden)
            return nullptr;
        const std::string path = key_path(k);
        if (auto it = g_overridden->find(path); it != g_overridden->end())
            return &it->second;
        for (auto it = g_overridden->lower_bound(path + "."); it != g_overridden->end(); ++it) {
            if (it->first.compare(0, path.size() + 1, path + ".") != 0)
                break;
            return &it->second;
        }
        return nullptr;
    }
    /// Where key k (or its value node n) was written: the --set argument, else the file.
    SourceLocation where(std::string_view k, const toml::source_region& r) const {
        if (const std::string* o = override_of(k))
            return {"--set " + *o, 1, 1};
        if (r.begin.line == 0)
            return where();
        return location_of(r, *file_);
    }
    SourceLocation where(std::string_view k) const {
        if (const std::string* o = override_of(k))
            return {"--set " + *o, 1, 1};
        if (t_)
            if (const toml::node* n = t_->get(k))
                return location_of(n->source(), *file_);
        return where();
    }
    [[noreturn]] void fail(std::string_view k, const std::string& msg) const {
        throw SceneError(where(k), key_path(k), msg);
    }
    /// A warning about key k, in the form of an error's message.
    std::string warning(std::string_view k, const std::string& msg) const {
        return located(where(k), key_path(k), msg);
    }
    /// A required key k is absent. A key of this table not read so far that is one edit
    /// from k (two for names of four or more letters) may be k mistyped: the error says
    /// where it is (it cannot say that the key is unknown: it may be a key read later).
    [[noreturn]] void missing(std::string_view k, const std::string& what) const {
        if (t_)
            for (auto&& [key, v] : *t_) {
                const std::string_view name = key.str();
                if (used_.count(std::string(name)) || name == k ||
                    edit_distance(name, k) > (k.size() < 4 ? 1u : 2u))
                    continue;
                const SourceLocation at = where(name, key.source());
                throw SceneError(where(k), key_path(k),
                                 what + " (" + at.file + ":" + std::to_string(at.line) + " has " +
                                     std::string(name) + ": a typo for " + std::string(k) + "?)");
            }
        fail(k, what);
    }
    static std::size_t edit_distance(std::string_view a, std::string_view b) {
        std::vector<std::size_t> row(b.size() + 1);
        for (std::size_t j = 0; j <= b.size(); ++j)
            row[j] = j;
        for (std::size_t i = 1; i <= a.size(); ++i) {
            std::size_t diag = row[0];
            row[0] = i;
            for (std::size_t j = 1; j <= b.size(); ++j) {
                const std::size_t up = row[j];
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
                diag = up;
            }
        }
        return row[b.size()];
    }

    const toml::node* node(std::string_view k) {
        used_.insert(std::string(k));
        return t_ ? t_->get(k) : nullptr;
    }
    bool has(std::string_view k) const { return t_ && t_->get(k); }

    real number(std::string_view k, std::optional<real> def = {}) {
        const toml::node* n = node(k);
        if (!n) {
            if (def)
                return *def;
            missing(k, "missing required number");
        }
        if (!n->is_number())
            fail(k, "expected a number, got " + type_name(*n));
        const real v = static_cast<real>(*n->value<double>());
        if (!std::isfinite(v))
            fail(k, "expected a finite number");
        return v;
    }
    real positive(std::string_view k, std::optional<real> def = {}) {
        const real v = number(k, def);
        if (!(v > 0))
            fail(k, "expected a positive number, got " + fmt(v));
        return v;
    }
    real in_range(std::string_view k, real lo, real hi, std::optional<real> def = {}) {
        const real v = number(k, def);
        if (!(v >= lo && v <= hi))
            fail(k, "expected a number in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(v));
        return v;
    }
    long integer(std::string_view k, long lo, long hi, long def) {
        const toml::node* n = node(k);
        if (!n)
            return def;
        if (!n->is_integer())
            fail(k, "expected an integer, got " + type_name(*n));
        const long v = static_cast<long>(*n->value<std::int64_t>());
        if (v < lo || v > hi)
            fail(k, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                        "], got " + std::to_string(v));
        return v;
    }
    std::string string(std::string_view k, std::optional<std::string> def = {}) {
        const toml::node* n = node(k);
        if (!n) {
            if (def)
                return *def;
            missing(k, "missing required string");
        }
        if (!n->is_string())
            fail(k, "expected a string, got " + type_name(*n));
        return *n->value<std::string>();
    }
    bool boolean(std::string_view k, bool def) {
        const toml::node* n = node(k);
        if (!n)
            return def;
        if (!n->is_boolean())
            fail(k, "expected true or false, got " + type_name(*n));
        return *n->value<bool>();
    }
    template <class Table>
    auto choice(std::string_view k, const Table& table, decltype(table[0].value) def) {
        if (!has(k)) {
            node(k);
            return def;
        }
        const std::string s = string(k);
        if (auto v = lookup(table, s))
            return *v;
        fail(k, "unknown name \"" + s + "\"; valid names: " + valid_names(table));
    }
    Vec2 vec2(std::string_view k, std::optional<Vec2> def = {}) {
        const toml::node* n = node(k);
        if (!n) {
            if (def)
                return *def;
            missing(k, "missing required [x, y] pair");
        }
        return to_vec2(*n, k);
    }
    Vec2 to_vec2(const toml::node& n, std::string_view k) const {
        const toml::array* a = n.as_array();
        if (!a || a->size() != 2)
            throw SceneError(
                where(k, n.source()), key_path(k),
                "expected a pair of numbers [x, y], got " +
                    (a ? "an array of " + std::to_string(a->size()) + " items" : type_name(n)));
        for (std::size_t i = 0; i < 2; ++i)
            if (!(*a)[i].is_number())
                throw SceneError(where(k, n.source()), key_path(k),
                                 std::string("expected a pair of numbers [x, y], but its ") +
                                     (i == 0 ? "x" : "y") + " is " + type_name((*a)[i]));
        const Vec2 v{static_cast<real>(*(*a)[0].value<double>()),
                     static_cast<real>(*(*a)[1].value<double>())};
        if (!std::isfinite(v.x) || !std::isfinite(v.y))
            throw SceneError(where(k, n.source()), key_path(k), "expected finite numbers");
        return v;
    }
    std::vector<Vec2> points(std::string_view k, std::size_t min_count) {
        const toml::node* n = node(k);
        if (!n)
            missing(k, "missing required list of points [[x, y], ...]");
        const toml::array* a = n->as_array();
        if (!a)
            fail(k, "expected a list of points [[x, y], ...], got " + type_name(*n));
        std::vector<Vec2> pts;
        for (const toml::node& e : *a)
            pts.push_back(to_vec2(e, k));
        if (pts.size() < min_count)
            fail(k, "expected at least " + std::to_string(min_count) + " points, got " +
                        std::to_string(pts.size()));
        return pts;
    }
    Section sub(std::string_view k) {
        const toml::node* n = node(k);
        if (n && !n->is_table())
            fail(k, "expected a table, got " + type_name(*n));
        return Section(n ? n->as_table() : nullptr, key_path(k), file_);
    }
    /// Reject every key this section has not asked for.
    void finish() const {
        if (!t_)
            return;
        for (auto&& [k, v] : *t_)
            if (!used_.count(std::string(k.str()))) {
                std::string known;
                for (const auto& u : used_)
                    known += (known.empty() ? "" : ", ") + u;
                throw SceneError(where(k.str(), k.source()), key_path(k.str()),
                                 "unknown key; valid keys here: " + known);
            }
    }

    static std::string fmt(real v) {
        char buf[64];
        auto r = std::to_chars(buf, buf + sizeof buf, v);
        return std::string(buf, r.ptr);
    }

  private:
    const toml::table* t_;
    std::string path_;
    const std::string* file_;
    std::set<std::string> used_;
};

/// Arrays of tables ([[phase]], [[fluid]], ...): each element as a Section.
std::vector<Section> table_array(Section& root, std::string_view k, const std::string* file) {
    std::vector<Section> out;
    const toml::node* n = root.node(k);
    if (!n)
        return out;
    const toml::array* a = n->as_array();
    if (!a)
        root.fail(k,
                  "expected an array of tables [[" + std::string(k) + "]], got " + type_name(*n));
    for (std::size_t i = 0; i < a->size(); ++i) {
        const toml::node& e = (*a)[i];
        if (!e.is_table())
            throw SceneError(root.where(k, e.source()),
                             std::string(k) + "[" + std::to_string(i) + "]",
                             "expected a table, got " + type_name(e));
        out.emplace_back(e.as_table(), std::string(k) + "[" + std::to_string(i) + "]", file);
    }
    return out;
}

/// toml++ 3.3 reaches __builtin_unreachable (undefined behaviour, found by fuzzing) when it
/// tests most code points in U+00A1-U+0499 for whitespace, which it does for any non-ASCII
/// character outside strings and comments, and after a backslash in a string. TOML allows none
/// there, so such a character is reported here, located, before toml++ sees it. Returns {line,
/// column} or {0, 0}.
std::pair<int, int> first_stray_non_ascii(const std::string& t) {
    std::size_t i = t.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0; // a UTF-8 byte-order mark
    int line = 1;
    std::size_t line_start = 0;
    auto at = [&](std::size_t k, const char* s) { return t.compare(k, std::strlen(s), s) == 0; };
    while (i < t.size()) {
        const char c = t[i];
        if (c == '\n') {
            ++line;
            line_start = ++i;
        } else if (c == '#') {
            while (i < t.size() && t[i] != '\n')
                ++i;
        } else if (at(i, "\"\"\"") || at(i, "'''")) {
            const std::string close = t.substr(i, 3);
            const bool basic = c == '"';
            for (i += 3; i < t.size() && !at(i, close.c_str()); ++i) {
                if (t[i] == '\n') {
                    ++line;
                    line_start = i + 1;
                } else if (basic && t[i] == '\\') {
                    // toml++ tests the characters after a backslash for whitespace (to trim
                    // it at a line end), so a non-ASCII one there is stray too.
                    std::size_t k = i + 1;
                    for (; k < t.size() && static_cast<unsigned char>(t[k]) < 0x80 &&
                           std::isspace(static_cast<unsigned char>(t[k]));
                         ++k)
                        if (t[k] == '\n') {
                            ++line;
                            line_start = k + 1;
                        }
                    if (k < t.size() && static_cast<unsigned char>(t[k]) >= 0x80)
                        return {line, static_cast<int>(k - line_start) + 1};
                    i = k == i + 1 ? k : k - 1; // past an escaped character, or the blanks
                }
            }
            i += 3;
        } else if (c == '"' || c == '\'') {
            for (++i; i < t.size() && t[i] != c && t[i] != '\n'; ++i)
                if (c == '"' && t[i] == '\\') {
                    std::size_t k = i + 1;
                    while (k < t.size() && (t[k] == ' ' || t[k] == '\t'))
                        ++k;
                    if (k < t.size() && static_cast<unsigned char>(t[k]) >= 0x80)
                        return {line, static_cast<int>(k - line_start) + 1};
                    ++i;
                }
            if (i < t.size() && t[i] == c)
                ++i;
        } else if (static_cast<unsigned char>(c) >= 0x80) {
            return {line, static_cast<int>(i - line_start) + 1};
        } else {
            ++i;
        }
    }
    return {0, 0};
}

/// The code points that toml++ 3.3 cannot test for whitespace (see above):
/// U+00A1-U+0499 and U+2C1E-U+3017 except U+3000. If the text holds any, a copy with each
/// replaced by as many 'x' as it has UTF-8 bytes, so toml++ can check the structure safely.
std::optional<std::string> defused_copy(const std::string& t) {
    std::optional<std::string> out;
    for (std::size_t i = 0; i < t.size();) {
        const auto b = static_cast<unsigned char>(t[i]);
        const std::size_t len = b < 0x80 ? 1 : b >= 0xF0 ? 4 : b >= 0xE0 ? 3 : b >= 0xC0 ? 2 : 1;
        if (len == 1 || i + len > t.size()) {
            ++i;
            continue;
        }
        char32_t c = b & (0xFF >> (len + 1));
        for (std::size_t k = 1; k < len; ++k)
            c = (c << 6) | (static_cast<unsigned char>(t[i + k]) & 0x3F);
        if ((c >= 0xA1 && c <= 0x499) || (c >= 0x2C1E && c <= 0x3017 && c != 0x3000)) {
            if (!out)
                out = t;
            out->replace(i, len, len, 'x');
        }
        i += len;
    }
    return out;
}

/// --set key.path=value: the value parsed as TOML (a bare word is taken as a string).
void apply_override(toml::table& doc, const std::string& arg) {
    const SourceLocation where{"--set " + arg, 1, 1};
    const auto eq = arg.find('=');
    if (eq == std::string::npos || eq == 0)
        throw SceneError(where, arg, "expected key.path=value");
    const std::string path = arg.substr(0, eq), text = arg.substr(eq + 1);
    toml::table parsed;
    try {
        if (first_stray_non_ascii(text).first != 0)
            throw toml::parse_error("non-ASCII bare word", toml::source_position{}, nullptr);
        if (const auto copy = defused_copy(text))
            (void)toml::parse("v = " + *copy, "--set " + arg);
        parsed = toml::parse("v = " + text, "--set " + arg);
    } catch (const toml::parse_error&) {
        parsed = toml::table{{"v", text}};
    }
    // Walk the path: components split at '.', "name[k]" indexes an array of tables.
    toml::table* t = &doc;
    std::istringstream ps(path);
    std::string comp;
    std::vector<std::string> comps;
    while (std::getline(ps, comp, '.'))
        comps.push_back(comp);
    for (std::size_t c = 0; c < comps.size(); ++c) {
        std::string name = comps[c];
        long index = -1;
        if (auto lb = name.find('['); lb != std::string::npos && name.back() == ']') {
            const std::string digits = name.substr(lb + 1, name.size() - lb - 2);
            if (digits.empty() || digits.size() > 9 ||
                digits.find_first_not_of("0123456789") != std::string::npos)
                throw SceneError(where, path, "expected an index name[k], k = 0, 1, ...");
            index = std::stol(digits);
            name = name.substr(0, lb);
        }
        if (name.empty())
            throw SceneError(where, path, "empty component in key path");
        if (c + 1 == comps.size()) {
            if (index >= 0)
                throw SceneError(where, path, "the last component cannot be indexed");
            parsed.get("v")->visit([&](auto&& v) { t->insert_or_assign(name, v); });
            return;
        }
        toml::node* n = t->get(name);
        if (index >= 0) {
            toml::array* a = n ? n->as_array() : nullptr;
            if (!a || index >= static_cast<long>(a->size()) || !(*a)[index].is_table())
                throw SceneError(where, path,
                                 "no table " + name + "[" + std::to_string(index) +
                                     "] in the scene");
            t = (*a)[static_cast<std::size_t>(index)].as_table();
        } else {
            if (!n) {
                t->insert(name, toml::table{});
                n = t->get(name);
            }
            if (!n->is_table())
                throw SceneError(where, path, name + " is not a table");
            t = n->as_table();
        }
    }
}

} // namespace

LoadedScene read_scene(const std::string& path, const std::vector<std::string>& overrides) {
    LoadedScene out;
    out.path = path;
    toml::table doc;
    if (std::error_code ec; std::filesystem::is_directory(path, ec))
        throw SceneError({path, 1, 1}, "(file)", "is a directory, not a scene file");
    try {
        if (std::ifstream f{path, std::ios::binary}) {
            const std::string text((std::istreambuf_iterator<char>(f)), {});
            if (const auto [line, col] = first_stray_non_ascii(text); line != 0)
                throw SceneError({path, line, col}, "(syntax)",
                                 "a non-ASCII character outside a string or comment, or after a "
                                 "backslash");
            // A malformed document can make toml++ read a character where this scan saw a
            // string: its structure is checked first on a copy without such characters.
            if (const auto copy = defused_copy(text))
                (void)toml::parse(*copy, path);
        }
        doc = toml::parse_file(path);
    } catch (const toml::parse_error& e) {
        SourceLocation l = location_of(e.source(), path);
        if (l.line == 0)
            throw SceneError({path, 1, 1}, "(file)", std::string(e.description()));
        throw SceneError(l, "(syntax)", std::string(e.description()));
    }
    std::map<std::string, std::string> overridden;
    for (const std::string& o : overrides) {
        apply_override(doc, o);
        overridden[o.substr(0, o.find('='))] = o;
    }
    g_overridden = &overridden;
    struct Reset {
        ~Reset() { g_overridden = nullptr; }
    } reset;

    const std::string* file = &out.path;
    Section root(&doc, "", file);
    SceneSpec& s = out.spec;

    // [scene]
    {
        Section m = root.sub("scene");
        s.name = m.string("name", std::string("scene"));
        s.description = m.string("description", std::string());
        m.finish();
    }
    // [domain]
    {
        Section d = root.sub("domain");
        if (!d.present())
            root.fail("domain", "missing required table [domain] (min = [x, y], max = [x, y])");
        s.domain_min = d.vec2("min");
        s.domain_max = d.vec2("max");
        if (!(s.domain_max.x > s.domain_min.x && s.domain_max.y > s.domain_min.y))
            d.fail("max", "must be above and to the right of domain.min");
        s.periodic_x = d.boolean("periodic_x", false);
        d.finish();
        out.locations["domain"] = d.where();
    }
    // [discretisation]
    {
        Section d = root.sub("discretisation");
        if (!d.present())
            root.fail("discretisation", "missing required table [discretisation] (dx = ...)");
        s.dx = d.positive("dx");
        s.h_over_dx = d.in_range("h_over_dx", 1.0, 2.5, 1.5);
        s.kernel = d.choice("kernel", kernel_names, KernelKind::wendland_c2);
        const real w = s.domain_max.x - s.domain_min.x, hgt = s.domain_max.y - s.domain_min.y;
        if (s.dx * 4 > std::min(w, hgt))
            d.fail("dx", "spacing " + Section::fmt(s.dx) +
                             " m leaves fewer than 4 particles "
                             "across the domain");
        if (s.periodic_x && w < 6 * s.h())
            d.fail("dx", "a periodic_x domain must be at least 3 cells of 2h = " +
                             Section::fmt(2 * s.h()) + " m wide (it is " + Section::fmt(w) +
                             " m): refine dx or lengthen the period");
        if (w / s.dx * hgt / s.dx > 5e8)
            d.fail("dx", "spacing " + Section::fmt(s.dx) +
                             " m gives more than 5e8 lattice sites in the domain");
        d.finish();
    }
    // [time]
    {
        Section t = root.sub("time");
        if (!t.present())
            root.fail("time", "missing required table [time] (end = ..., output_interval = ...)");
        s.end_time = t.positive("end");
        s.output_interval = t.positive("output_interval");
        if (s.output_interval > s.end_time)
            t.fail("output_interval",
                   "is longer than the run (time.end = " + Section::fmt(s.end_time) + " s)");
        if (s.end_time / s.output_interval > 1e6)
            t.fail("output_interval", "would write more than a million frames");
        s.cfl = t.in_range("cfl", real(1e-3), real(1.0), real(0.2));
        s.dt_min = t.positive("dt_min", 1e-9);
        s.log_interval = t.number("log_interval", 0.0);
        if (s.log_interval < 0)
            t.fail("log_interval", "must be >= 0 (0: log at every output)");
        t.finish();
    }
    // [physics]
    {
        Section p = root.sub("physics");
        s.gravity = p.vec2("gravity", Vec2{0, -real(9.81)});
        // In a periodic_x channel the free surface is a line y = const, so an x part only
        // drives the flow along the period (an inclined infinite layer in the slope's
        // frame); the hydrostatic start and density diffusion use the y part.
        if (s.gravity.x != 0 && !s.periodic_x)
            p.fail("gravity", "must be along y (the hydrostatic start and density diffusion "
                              "assume it), unless domain.periodic_x = true");
        if (s.gravity.y > 0)
            out.warnings.push_back(p.warning(
                "gravity", "points up (+y): the fluid will fall upward; down is [0.0, -9.81]"));
        s.continuity = p.choice("continuity", continuity_names, ContinuityForm::density);
        if (p.has("continuity"))
            out.locations["physics.continuity"] = p.where("continuity");
        s.pressure_gradient =
            p.choice("pressure_gradient", pressure_gradient_names, PressureGradient::symmetric);
        s.interface_k = p.in_range("interface_k", 0.0, 1.0, 0.05);
        for (const char* k : {"pressure_gradient", "interface_k"})
            if (p.has(k))
                out.locations[std::string("physics.") + k] = p.where(k);
        s.density_diffusion = p.choice("density_diffusion", density_diffusion_names,
                                       DensityDiffusionKind::fourtakas2019);
        s.delta = p.in_range("delta", 0.0, 1.0, 0.1);
        if (s.density_diffusion == DensityDiffusionKind::none && p.has("delta"))
            p.fail("delta", "is set but density_diffusion = \"none\"");
        s.viscosity = p.choice("viscosity", viscosity_names, ViscosityKind::artificial);
        s.alpha = p.in_range("alpha", 0.0, 2.0, 0.01);
        if (s.viscosity != ViscosityKind::artificial && p.has("alpha"))
            p.fail("alpha", "is the artificial viscosity coefficient, but viscosity = \"" +
                                std::string(name_of(viscosity_names, s.viscosity)) + "\"");
        s.sps_cs = p.in_range("sps_cs", 0.0, 1.0, 0.12);
        s.sps_ci = p.in_range("sps_ci", 0.0, 1.0, 0.0066);
        s.viscosity_average =
            p.choice("viscosity_average", viscosity_average_names, ViscosityAverage::harmonic);
        s.rheology_form = p.choice("rheology_form", rheology_form_names, RheologyForm::morris);
        if (p.has("rheology_form"))
            out.locations["physics.rheology_form"] = p.where("rheology_form");
        out.locations["physics"] = p.where("viscosity");
        if (s.viscosity != ViscosityKind::laminar_sps && (p.has("sps_cs") || p.has("sps_ci")))
            p.fail(p.has("sps_cs") ? "sps_cs" : "sps_ci",
                   "SPS constants are set but viscosity is not \"laminar_sps\"");
        p.finish();
    }
    // [boundary]
    {
        Section b = root.sub("boundary");
        s.boundary = b.choice("type", boundary_names, BoundaryKind::dynamic);
        s.wall_spacing = b.number("spacing", 0.0);
        if (s.wall_spacing < 0 || (s.wall_spacing > 0 && s.wall_spacing > 2 * s.h()))
            b.fail("spacing", "must be in (0, 2h] (0 or absent: the default of the type)");
        s.wall_layers = static_cast<int>(b.integer("layers", 1, 10, 0));
        if (s.boundary == BoundaryKind::repulsive && b.has("layers"))
            b.fail("layers", "applies to dynamic walls only; repulsive walls are one row");
        if (b.has("still_water_level"))
            s.still_water_level = b.positive("still_water_level");
        else
            b.node("still_water_level");
        s.repulsive_k = b.positive("repulsive_k", 20.0);
        s.repulsive_depth_factor = b.boolean("depth_factor", true);
        s.wall_density = b.choice("wall_density", wall_density_names, WallDensity::continuity);
        if (s.boundary == BoundaryKind::repulsive && b.has("wall_density"))
            b.fail("wall_density", "applies to dynamic walls only (boundary.type = \"dynamic\")");
        s.wall_continuity =
            b.choice("wall_continuity", wall_continuity_names, WallContinuity::wall_line);
        if (b.has("wall_continuity") && !s.mdbc())
            b.fail("wall_continuity", "applies to mDBC walls only (boundary.type = \"dynamic\" "
                                      "with boundary.wall_density = \"extrapolated\")");
        if (s.boundary == BoundaryKind::dynamic &&
            (b.has("still_water_level") || b.has("repulsive_k") || b.has("depth_factor")))
            b.fail(b.has("repulsive_k")    ? "repulsive_k"
                   : b.has("depth_factor") ? "depth_factor"
                                           : "still_water_level",
                   "applies to repulsive walls only (boundary.type = \"repulsive\")");
        b.finish();
    }
    // [[phase]]
    for (Section& ph : table_array(root, "phase", file)) {
        PhaseSpec p;
        p.name = ph.string("name");
        for (const PhaseSpec& q : s.phases)
            if (q.name == p.name)
                ph.fail("name", "phase \"" + p.name + "\" is defined twice");
        p.rho0 = ph.positive("rho0");
        if (p.rho0 < 100)
            out.warnings.push_back(ph.warning(
                "rho0", "is " + Section::fmt(p.rho0) +
                            " kg/m^3: densities are in kg/m^3 (water 1000, saturated soil "
                            "~2000); for a liquid or a soil " +
                            Section::fmt(p.rho0) + " looks like g/cm^3 (for a gas, ignore this)"));
        const bool has_c0 = ph.has("c0"), has_speed = ph.has("max_speed");
        if (has_c0 == has_speed)
            ph.fail(has_c0 ? "max_speed" : "c0",
                    "give exactly one of c0 (speed of sound, m/s) or max_speed (the largest "
                    "expected flow speed; c0 = c0_factor * max_speed)");
        if (has_c0) {
            p.c0 = ph.positive("c0");
            if (ph.has("c0_factor"))
                ph.fail("c0_factor", "applies with max_speed only");
            ph.node("max_speed");
            ph.node("c0_factor");
        } else {
            p.c0 = ph.positive("max_speed") * ph.in_range("c0_factor", 1.0, 1000.0, 10.0);
            ph.node("c0");
        }
        // The acoustic step alone, cfl h / c0, must stay above the floor a step may not
        // fall below (time.dt_min): otherwise the run could only fail at its first step.
        if (const real dt_c = s.cfl * s.h() / p.c0; !(dt_c >= s.dt_min))
            ph.fail(has_c0 ? "c0" : "max_speed",
                    "gives c0 = " + Section::fmt(p.c0) +
                        " m/s and an acoustic time step cfl h / c0 = " + Section::fmt(dt_c) +
                        " s, below time.dt_min = " + Section::fmt(s.dt_min) + " s");
        p.nu = ph.number("nu", 1.0e-6);
        if (p.nu < 0)
            ph.fail("nu", "kinematic viscosity must be >= 0");
        p.gamma = ph.in_range("gamma", 1.0, 10.0, 7.0);
        p.rheology = ph.choice("rheology", rheology_names, RheologyKind::newtonian);
        static const char* hbp_keys[] = {"mu0",
                                         "n",
                                         "m",
                                         "friction_angle",
                                         "bed_friction_angle",
                                         "cohesion",
                                         "eta_max",
                                         "yield_pressure",
                                         "friction_law",
                                         "mu_s",
                                         "mu_2",
                                         "i0",
                                         "grain_diameter",
                                         "grain_density",
                                         "nonlocal_amplitude"};
        static const char* mu_i_keys[] = {"mu_s", "mu_2", "i0", "grain_diameter", "grain_density"};
        if (p.rheology == RheologyKind::hbp) {
            if (ph.has("nu"))
                ph.fail("nu", "a \"hbp\" phase takes its viscosity from mu0, n, m and the "
                              "yield stress, not nu");
            p.mu0 = ph.positive("mu0");
            p.n = ph.in_range("n", real(0.05), real(3.0), real(1.0));
            p.m = ph.positive("m", 100.0);
            p.friction_angle = ph.in_range("friction_angle", 0.0, 89.0, 0.0);
            // An angle below 1.6 degrees is most likely radians (1.6 rad = 92 degrees).
            const auto radians_slip = [&](const char* key, real deg) {
                if (deg > 0 && deg < real(1.6))
                    out.warnings.push_back(ph.warning(
                        key, "is " + Section::fmt(deg) +
                                 " degrees: angles are in degrees; in radians it would be " +
                                 Section::fmt(
                                     std::round(deg * (180 / std::numbers::pi_v<real>)*10) / 10) +
                                 " degrees"));
            };
            radians_slip("friction_angle", p.friction_angle);
            if (ph.has("bed_friction_angle")) {
                p.bed_friction_angle = ph.in_range("bed_friction_angle", 0.0, 89.0, 0.0);
                radians_slip("bed_friction_angle", p.bed_friction_angle);
            }
            ph.node("bed_friction_angle"); // optional, listed among the valid keys
            p.cohesion = ph.number("cohesion", 0.0);
            if (p.cohesion < 0)
                ph.fail("cohesion", "must be >= 0 [Pa]");
            p.eta_max = ph.positive("eta_max", 1.0e3);
            p.yield_pressure =
                ph.choice("yield_pressure", yield_pressure_names, YieldPressure::total);
            if (p.yield_pressure == YieldPressure::effective)
                out.locations[ph.path() + ".yield_pressure"] = ph.where("yield_pressure");
            p.friction_law =
                ph.choice("friction_law", friction_law_names, FrictionLaw::mohr_coulomb);
            if (p.rate_dependent()) {
                if (ph.has("bed_friction_angle"))
                    ph.fail("bed_friction_angle",
                            "applies to friction_law = \"mohr_coulomb\" only (with \"mu_i\" "
                            "or \"nonlocal\" the wall pairs take the mu(I) law)");
                p.mu_s = ph.in_range("mu_s", 0.0, 10.0, 0.38);
                p.mu_2 = ph.in_range("mu_2", 0.0, 10.0, 0.64);
                if (p.mu_2 < p.mu_s)
                    ph.fail("mu_2", "must be >= mu_s (the friction grows with the inertial "
                                    "number I)");
                p.i0 = ph.positive("i0", 0.279);
                p.grain_diameter = ph.positive("grain_diameter");
                p.grain_density = ph.positive("grain_density", p.rho0);
                if (p.friction_law == FrictionLaw::nonlocal)
                    p.nonlocal_amplitude = ph.in_range("nonlocal_amplitude", 0.0, 10.0, 0.48);
                else if (ph.has("nonlocal_amplitude"))
                    ph.fail("nonlocal_amplitude", "applies to friction_law = \"nonlocal\" only");
            } else {
                for (const char* k : mu_i_keys)
                    if (ph.has(k))
                        ph.fail(k, "applies to friction_law = \"mu_i\" or \"nonlocal\" only");
                if (ph.has("nonlocal_amplitude"))
                    ph.fail("nonlocal_amplitude", "applies to friction_law = \"nonlocal\" only");
            }
            p.nu = p.mu0 / p.rho0; // for reports only
        } else {
            for (const char* k : hbp_keys)
                if (ph.has(k))
                    ph.fail(k, "applies to rheology = \"hbp\" only");
        }
        ph.finish();
        out.locations[ph.path()] = ph.where();
        s.phases.push_back(p);
    }
    if (s.non_newtonian() && s.viscosity != ViscosityKind::laminar &&
        s.viscosity != ViscosityKind::laminar_sps)
        throw SceneError(out.locations.count("physics") ? out.locations["physics"]
                                                        : SourceLocation{path, 1, 1},
                         "physics.viscosity",
                         "a phase has rheology = \"hbp\": its viscosity acts through the "
                         "laminar term, so viscosity must be \"laminar\" or \"laminar_sps\"");
    if (s.phases.empty())
        root.fail("phase", "no [[phase]] defined: a scene needs at least one");
    if (s.phases.size() > 255)
        root.fail("phase", "at most 255 phases");
    auto phase_index = [&](Section& sec, const std::string& name) {
        for (std::size_t k = 0; k < s.phases.size(); ++k)
            if (s.phases[k].name == name)
                return static_cast<int>(k);
        std::string names;
        for (const PhaseSpec& q : s.phases)
            names += (names.empty() ? "\"" : ", \"") + q.name + "\"";
        sec.fail("phase", "phase \"" + name + "\" is not defined; defined phases: " + names);
    };
    // [[motion]]
    for (Section& mo : table_array(root, "motion", file)) {
        MotionSpec m;
        m.name = mo.string("name");
        for (const MotionSpec& q : s.motions)
            if (q.name == m.name)
                mo.fail("name", "motion \"" + m.name + "\" is defined twice");
        m.kind = mo.choice("type", motion_names, MotionKind::linear);
        m.start = mo.number("start", 0.0);
        m.end = mo.number("end", s.end_time);
        if (!(m.end > m.start))
            mo.fail("end", "must be after start");
        if (m.kind == MotionKind::linear) {
            m.velocity = mo.vec2("velocity");
            if (mo.has("amplitude") || mo.has("period"))
                mo.fail(mo.has("amplitude") ? "amplitude" : "period",
                        "applies to type = \"sinusoidal\" only");
        } else {
            m.amplitude = mo.vec2("amplitude");
            m.period = mo.positive("period");
            if (mo.has("velocity"))
                mo.fail("velocity", "applies to type = \"linear\" only");
        }
        mo.finish();
        out.locations[mo.path()] = mo.where();
        s.motions.push_back(m);
    }
    // [[fluid]]
    for (Section& fl : table_array(root, "fluid", file)) {
        FluidRegion r;
        r.label = fl.path();
        r.phase = fl.string("phase");
        r.phase_index = phase_index(fl, r.phase);
        const bool box = fl.has("box_min") || fl.has("box_max"), poly = fl.has("polygon");
        if (box == poly)
            fl.fail(poly ? "polygon" : "box_min",
                    "give either box_min and box_max, or polygon, for the region");
        if (box) {
            const Vec2 lo = fl.vec2("box_min"), hi = fl.vec2("box_max");
            if (!(hi.x > lo.x && hi.y > lo.y))
                fl.fail("box_max", "must be above and to the right of box_min");
            r.polygon = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
            fl.node("polygon");
        } else {
            r.polygon = fl.points("polygon", 3);
            for (std::size_t k = 0; k < r.polygon.size(); ++k)
                if (r.polygon[k].x == r.polygon[(k + 1) % r.polygon.size()].x &&
                    r.polygon[k].y == r.polygon[(k + 1) % r.polygon.size()].y)
                    fl.fail("polygon", "points " + std::to_string(k + 1) + " and " +
                                           std::to_string((k + 1) % r.polygon.size() + 1) +
                                           " are the same point");
            if (const auto cross = first_crossing(r.polygon))
                fl.fail("polygon", "crosses itself: edges " + std::to_string(cross->first + 1) +
                                       " and " + std::to_string(cross->second + 1) +
                                       " (counting from the first point) meet; give the "
                                       "region's outline in order, without crossings");
            if (polygon_area(r.polygon) <= 0)
                fl.fail("polygon", "has zero area");
            fl.node("box_min");
            fl.node("box_max");
        }
        fl.finish();
        out.locations[r.label] = fl.where();
        out.locations[r.label + ".polygon"] = fl.where(!box                        ? "polygon"
                                                       : fl.override_of("box_max") ? "box_max"
                                                                                   : "box_min");
        if (box)
            out.key_names[r.label + ".polygon"] = r.label + ".box_min/box_max";
        s.fluids.push_back(r);
    }
    if (s.fluids.empty())
        root.fail("fluid", "no [[fluid]] region defined: a scene needs at least one");
    for (std::size_t k = 0; k < s.phases.size(); ++k) {
        bool used = false;
        for (const FluidRegion& r : s.fluids)
            used = used || r.phase_index == static_cast<int>(k);
        if (!used)
            out.warnings.push_back(located(
                out.locations["phase[" + std::to_string(k) + "]"],
                "phase[" + std::to_string(k) + "].name",
                "phase \"" + s.phases[k].name +
                    "\" fills no [[fluid]] region: no particle has it (walls take the phase "
                    "of the fluid beside them)"));
    }
    // Two phases in the fluid regions: the two-phase model (method.md §3).
    auto fail_at = [&](const std::string& loc, const std::string& key, const std::string& msg) {
        throw SceneError(out.locations.count(loc) ? out.locations[loc] : SourceLocation{path, 1, 1},
                         key, msg);
    };
    if (!s.non_newtonian() && out.locations.count("physics.rheology_form"))
        fail_at("physics.rheology_form", "physics.rheology_form",
                "is how a yield-stress (non-Newtonian) phase's stress acts, but no phase has a "
                "rheology other than \"newtonian\"");
    if (s.multiphase()) {
        if (out.locations.count("physics.continuity") && s.continuity == ContinuityForm::density)
            fail_at("physics.continuity", "physics.continuity",
                    "the fluid regions hold two phases: across their density jump only the "
                    "volume form holds (method eq. 6); use \"volume\" or leave it out");
        s.continuity = ContinuityForm::volume;
        // The symmetric form of eq. 7 drives a spurious flow along a density interface at
        // rest (1.3 m/s within 0.3 s in cases/two_layer_hydrostatic, against 0.02 m/s
        // with the volume form): the volume form is the two-phase default.
        if (!out.locations.count("physics.pressure_gradient"))
            s.pressure_gradient = PressureGradient::volume;
        if (s.viscosity != ViscosityKind::laminar && s.viscosity != ViscosityKind::laminar_sps)
            fail_at("physics", "physics.viscosity",
                    "the fluid regions hold two phases, whose interface uses the Owen mixture "
                    "viscosity (method eq. 17) of the laminar term: viscosity must be "
                    "\"laminar\" or \"laminar_sps\"");
    } else {
        for (const char* k : {"pressure_gradient", "interface_k"})
            if (out.locations.count(std::string("physics.") + k))
                fail_at(std::string("physics.") + k, std::string("physics.") + k,
                        "applies to two-phase scenes only (the fluid regions hold one phase)");
        for (std::size_t k = 0; k < s.phases.size(); ++k)
            if (s.phases[k].yield_pressure == YieldPressure::effective)
                fail_at("phase[" + std::to_string(k) + "].yield_pressure",
                        "phase[" + std::to_string(k) + "].yield_pressure",
                        "\"effective\" subtracts the pore pressure of a carrier fluid, but the "
                        "fluid regions hold one phase; use \"total\" or \"overburden\"");
    }
    // [[wall]]
    for (Section& wa : table_array(root, "wall", file)) {
        WallSpec w;
        w.label = wa.path();
        w.points = wa.points("points", 2);
        for (std::size_t k = 1; k < w.points.size(); ++k)
            if (norm(w.points[k] - w.points[k - 1]) < 1e-12)
                wa.fail("points",
                        "two consecutive points coincide (point " + std::to_string(k) + ")");
        w.flip_normal = wa.boolean("flip_normal", false);
        w.free_slip = wa.boolean("free_slip", false);
        w.motion = wa.string("motion", std::string());
        if (!w.motion.empty()) {
            for (std::size_t k = 0; k < s.motions.size(); ++k)
                if (s.motions[k].name == w.motion)
                    w.motion_index = static_cast<int>(k);
            if (w.motion_index < 0)
                wa.fail("motion", "motion \"" + w.motion + "\" is not defined in a [[motion]]");
        }
        wa.finish();
        out.locations[w.label] = wa.where();
        out.locations[w.label + ".points"] = wa.where("points");
        s.walls.push_back(w);
    }
    if (s.walls.empty() && s.boundary == BoundaryKind::repulsive)
        root.fail("wall", "boundary.type = \"repulsive\" but no [[wall]] is defined");
    // A continuity (DBC) wall that slides along itself is not smooth: the density pulses of
    // its particles passing the first fluid rows push and drag the fluid (docs/scene-format.md,
    // free_slip; measured on tests/scenes/sliding_wall.toml).
    if (s.boundary == BoundaryKind::dynamic && s.wall_density == WallDensity::continuity)
        for (const WallSpec& w : s.walls) {
            if (w.motion_index < 0)
                continue;
            const MotionSpec& m = s.motions[static_cast<std::size_t>(w.motion_index)];
            const Vec2 d = m.kind == MotionKind::linear ? m.velocity : m.amplitude;
            bool slides = false;
            for (std::size_t k = 1; k < w.points.size(); ++k) {
                const Vec2 t = w.points[k] - w.points[k - 1];
                slides = slides || std::abs(d.x * t.x + d.y * t.y) > real(1e-3) * norm(d) * norm(t);
            }
            if (slides) {
                out.warnings.push_back(located(
                    out.locations[w.label + ".points"], w.label + ".motion",
                    "the wall moves along itself (motion \"" + w.motion +
                        "\") with boundary.wall_density = \"continuity\", whose sliding "
                        "particles push and drag the fluid by their density pulses even with "
                        "free_slip; boundary.wall_density = \"extrapolated\" (mDBC) keeps it "
                        "smooth (docs/scene-format.md, free_slip)"));
            }
        }
    // [output]
    {
        Section o = root.sub("output");
        s.fields = output_field_names(s.non_newtonian(), s.multiphase(), s.nonlocal());
        if (const toml::node* n = o.node("fields")) {
            const toml::array* a = n->as_array();
            if (!a)
                o.fail("fields", "expected a list of field names");
            s.fields.clear();
            for (const toml::node& e : *a) {
                const auto v = e.value<std::string>();
                const auto valid =
                    output_field_names(s.non_newtonian(), s.multiphase(), s.nonlocal());
                if (!v || std::find(valid.begin(), valid.end(), *v) == valid.end()) {
                    std::string names;
                    for (const auto& f : valid)
                        names += (names.empty() ? "" : ", ") + f;
                    throw SceneError(o.where("fields", e.source()), "output.fields",
                                     "unknown field " + (v ? "\"" + *v + "\"" : type_name(e)) +
                                         "; valid fields: " + names);
                }
                s.fields.push_back(*v);
            }
        }
        s.compress = o.boolean("compress", true);
        o.finish();
    }
    // [limits]: runtime fault bounds.
    {
        Section l = root.sub("limits");
        s.min_density_ratio = l.in_range("min_density_ratio", 0.0, 1.0, 0.5);
        s.max_density_ratio = l.in_range("max_density_ratio", 1.0, 1000.0, 1.5);
        out.locations["limits.min_density_ratio"] = l.where("min_density_ratio");
        out.locations["limits.max_density_ratio"] = l.where("max_density_ratio");
        l.finish();
    }
    // Provenance written into resolved scenes: accepted and ignored.
    {
        Section pv = root.sub("provenance");
        pv.node("git_revision");
        pv.node("sedisph_version");
        pv.finish();
    }
    root.finish();
    return out;
}

std::optional<DensityBreach> density_breach(const Particles& P, const SceneSpec& spec) {
    for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.kind[i] != Kind::fluid)
            continue;
        const real r = P.rho[i] / spec.phases[P.phase[i]].rho0;
        if (r > spec.max_density_ratio || r < spec.min_density_ratio)
            return DensityBreach{i, r > spec.max_density_ratio, r};
    }
    return std::nullopt;
}

void check_initial_state(const LoadedScene& scene, const Particles& P) {
    // The initial density is hydrostatic (above rho0 at depth): limits tighter than that
    // would stop the run at its first check, with frame 0 as its "last valid" frame.
    const auto b = density_breach(P, scene.spec);
    if (!b)
        return;
    const std::string key = b->above ? "limits.max_density_ratio" : "limits.min_density_ratio";
    const auto at = scene.locations.find(key);
    std::ostringstream o;
    o << "the initial state already breaks it: rho/rho0 = " << b->ratio << " on particle id "
      << P.id[b->index] << " at (" << P.x[b->index] << ", " << P.y[b->index]
      << ") (the initial density is hydrostatic)";
    throw SceneError(at != scene.locations.end() ? at->second : SourceLocation{scene.path, 1, 1},
                     key, o.str());
}

namespace {
/// A builder finding (label, key, message) as a SceneError at the scene item it names.
SceneError located(const LoadedScene& scene, const std::string& label, const std::string& key,
                   const std::string& message) {
    auto it = scene.locations.find(label + "." + key);
    if (it == scene.locations.end())
        it = scene.locations.find(label);
    const SourceLocation where =
        it != scene.locations.end() ? it->second : SourceLocation{scene.path, 1, 1};
    const auto name = scene.key_names.find(label + "." + key);
    return SceneError(where, name != scene.key_names.end() ? name->second : label + "." + key,
                      message);
}
} // namespace

std::vector<std::string> geometry_warnings(const LoadedScene& scene, const BuiltScene& built) {
    std::vector<std::string> out;
    for (const BuiltScene::Warning& w : built.warnings)
        out.push_back(located(scene, w.label, w.key, w.message).what());
    return out;
}

BuiltScene build_checked(const LoadedScene& scene) {
    try {
        BuiltScene built = build_particles(scene.spec);
        check_initial_state(scene, built.particles);
        return built;
    } catch (const GeometryError& e) {
        throw located(scene, e.label, e.key, e.what());
    }
}

namespace {
std::string num(real v) {
    if (std::isinf(v))
        return v > 0 ? "inf" : "-inf";
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    std::string s(buf, r.ptr);
    if (s.find_first_of(".eE") == std::string::npos && s.find("inf") == std::string::npos &&
        s.find("nan") == std::string::npos)
        s += ".0";
    return s;
}
std::string vec(Vec2 v) {
    std::string s("[");
    s.append(num(v.x)).append(", ").append(num(v.y)).append("]");
    return s;
}
std::string quoted(const std::string& s) {
    std::string o = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\')
            o += '\\';
        if (c == '\n') {
            o += "\\n";
            continue;
        }
        o += c;
    }
    return o + "\"";
}
} // namespace

std::string resolved_toml(const SceneSpec& s, const std::string& git_revision) {
    std::ostringstream o;
    o << "# Resolved scene: every default filled in. `sedisph run` reads it as it is.\n\n";
    o << "[provenance]\ngit_revision = " << quoted(git_revision) << "\n\n";
    o << "[scene]\nname = " << quoted(s.name) << "\ndescription = " << quoted(s.description)
      << "\n\n";
    o << "[domain]\nmin = " << vec(s.domain_min) << "\nmax = " << vec(s.domain_max)
      << "\nperiodic_x = " << (s.periodic_x ? "true" : "false") << "\n\n";
    o << "[discretisation]\ndx = " << num(s.dx) << "\nh_over_dx = " << num(s.h_over_dx)
      << "\nkernel = " << quoted(std::string(name_of(kernel_names, s.kernel))) << "\n\n";
    o << "[time]\nend = " << num(s.end_time) << "\noutput_interval = " << num(s.output_interval)
      << "\ncfl = " << num(s.cfl) << "\ndt_min = " << num(s.dt_min)
      << "\nlog_interval = " << num(s.log_interval) << "\n\n";
    o << "[limits]\nmin_density_ratio = " << num(s.min_density_ratio)
      << "\nmax_density_ratio = " << num(s.max_density_ratio) << "\n\n";
    o << "[physics]\ngravity = " << vec(s.gravity)
      << "\ncontinuity = " << quoted(std::string(name_of(continuity_names, s.continuity)))
      << "\ndensity_diffusion = "
      << quoted(std::string(name_of(density_diffusion_names, s.density_diffusion))) << "\n";
    if (s.density_diffusion != DensityDiffusionKind::none)
        o << "delta = " << num(s.delta) << "\n";
    o << "viscosity = " << quoted(std::string(name_of(viscosity_names, s.viscosity))) << "\n";
    if (s.viscosity == ViscosityKind::artificial)
        o << "alpha = " << num(s.alpha) << "\n";
    if (s.viscosity == ViscosityKind::laminar_sps)
        o << "sps_cs = " << num(s.sps_cs) << "\nsps_ci = " << num(s.sps_ci) << "\n";
    o << "viscosity_average = "
      << quoted(std::string(name_of(viscosity_average_names, s.viscosity_average))) << "\n";
    if (s.non_newtonian())
        o << "rheology_form = "
          << quoted(std::string(name_of(rheology_form_names, s.rheology_form))) << "\n";
    if (s.multiphase())
        o << "pressure_gradient = "
          << quoted(std::string(name_of(pressure_gradient_names, s.pressure_gradient)))
          << "\ninterface_k = " << num(s.interface_k) << "\n";
    o << "\n[boundary]\ntype = " << quoted(std::string(name_of(boundary_names, s.boundary)))
      << "\nspacing = " << num(s.wall_spacing) << "\n";
    if (s.boundary == BoundaryKind::dynamic) {
        if (s.wall_layers > 0)
            o << "layers = " << s.wall_layers << "\n";
        o << "wall_density = " << quoted(std::string(name_of(wall_density_names, s.wall_density)))
          << "\n";
        if (s.wall_density == WallDensity::extrapolated)
            o << "wall_continuity = "
              << quoted(std::string(name_of(wall_continuity_names, s.wall_continuity))) << "\n";
    } else {
        if (!std::isnan(s.still_water_level))
            o << "still_water_level = " << num(s.still_water_level) << "\n";
        o << "repulsive_k = " << num(s.repulsive_k) << "\n"
          << "depth_factor = " << (s.repulsive_depth_factor ? "true" : "false") << "\n";
    }
    for (const PhaseSpec& p : s.phases) {
        o << "\n[[phase]]\nname = " << quoted(p.name) << "\nrho0 = " << num(p.rho0)
          << "\nc0 = " << num(p.c0) << "\ngamma = " << num(p.gamma)
          << "\nrheology = " << quoted(std::string(name_of(rheology_names, p.rheology))) << "\n";
        if (p.non_newtonian())
            o << "mu0 = " << num(p.mu0) << "\nn = " << num(p.n) << "\nm = " << num(p.m)
              << "\nfriction_angle = " << num(p.friction_angle)
              << (p.bed_friction_angle >= 0 ? "\nbed_friction_angle = " + num(p.bed_friction_angle)
                                            : std::string())
              << "\ncohesion = " << num(p.cohesion) << "\neta_max = " << num(p.eta_max)
              << "\nyield_pressure = "
              << quoted(std::string(name_of(yield_pressure_names, p.yield_pressure)))
              << "\nfriction_law = "
              << quoted(std::string(name_of(friction_law_names, p.friction_law))) << "\n";
        if (p.non_newtonian() && p.rate_dependent())
            o << "mu_s = " << num(p.mu_s) << "\nmu_2 = " << num(p.mu_2) << "\ni0 = " << num(p.i0)
              << "\ngrain_diameter = " << num(p.grain_diameter)
              << "\ngrain_density = " << num(p.grain_density) << "\n";
        if (p.non_newtonian() && p.friction_law == FrictionLaw::nonlocal)
            o << "nonlocal_amplitude = " << num(p.nonlocal_amplitude) << "\n";
        if (!p.non_newtonian())
            o << "nu = " << num(p.nu) << "\n";
    }
    for (const MotionSpec& m : s.motions) {
        o << "\n[[motion]]\nname = " << quoted(m.name)
          << "\ntype = " << quoted(std::string(name_of(motion_names, m.kind)))
          << "\nstart = " << num(m.start) << "\nend = " << num(m.end) << "\n";
        if (m.kind == MotionKind::linear)
            o << "velocity = " << vec(m.velocity) << "\n";
        else
            o << "amplitude = " << vec(m.amplitude) << "\nperiod = " << num(m.period) << "\n";
    }
    for (const FluidRegion& f : s.fluids) {
        o << "\n[[fluid]]\nphase = " << quoted(f.phase) << "\npolygon = [";
        for (std::size_t k = 0; k < f.polygon.size(); ++k)
            o << (k ? ", " : "") << vec(f.polygon[k]);
        o << "]\n";
    }
    for (const WallSpec& w : s.walls) {
        o << "\n[[wall]]\npoints = [";
        for (std::size_t k = 0; k < w.points.size(); ++k)
            o << (k ? ", " : "") << vec(w.points[k]);
        o << "]\nflip_normal = " << (w.flip_normal ? "true" : "false")
          << "\nfree_slip = " << (w.free_slip ? "true" : "false") << "\n";
        if (!w.motion.empty())
            o << "motion = " << quoted(w.motion) << "\n";
    }
    o << "\n[output]\nfields = [";
    for (std::size_t k = 0; k < s.fields.size(); ++k)
        o << (k ? ", " : "") << quoted(s.fields[k]);
    o << "]\ncompress = " << (s.compress ? "true" : "false") << "\n";
    return o.str();
}

} // namespace sedisph::io
