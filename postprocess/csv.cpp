#include "csv.hpp"

#include "io/atomic_file.hpp"

#include "run_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace sedisph::post {

namespace fs = std::filesystem;

namespace {
std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos)
        return "";
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ','))
        cells.push_back(trim(cell));
    if (!line.empty() && line.back() == ',')
        cells.emplace_back();
    return cells;
}

bool parse_number(const std::string& s, double& v) {
    if (s == "nan" || s == "NaN" || s == "NAN") {
        v = std::nan("");
        return true;
    }
    if (s.empty())
        return false;
    errno = 0;
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return errno == 0 && end == s.c_str() + s.size();
}
} // namespace

int Table::column(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name)
            return static_cast<int>(i);
    return -1;
}

std::vector<double> Table::values(std::size_t col) const {
    std::vector<double> v;
    v.reserve(rows.size());
    for (const auto& r : rows)
        v.push_back(r.at(col));
    return v;
}

Table read_csv(const fs::path& file) {
    std::ifstream in(file);
    if (!in)
        throw PostError(file.string() + ": cannot open the CSV file");
    Table t;
    std::string line;
    std::size_t lineno = 0;
    while (std::getline(in, line)) {
        ++lineno;
        if (lineno == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0)
            line.erase(0, 3); // a UTF-8 byte-order mark (spreadsheet exports), not part of a name
        const std::string s = trim(line);
        if (s.empty())
            continue;
        if (s[0] == '#') {
            t.comments.push_back(trim(s.substr(1)));
            continue;
        }
        const auto cells = split(s);
        if (t.names.empty()) {
            double dummy = 0;
            if (parse_number(cells[0], dummy))
                throw PostError(file.string() + ":" + std::to_string(lineno) +
                                ": expected a header line of column names before the numbers "
                                "(e.g. \"T,Z\"), found \"" +
                                s + "\"");
            t.names = cells;
            continue;
        }
        if (cells.size() != t.names.size())
            throw PostError(file.string() + ":" + std::to_string(lineno) + ": " +
                            std::to_string(cells.size()) + " values but the header has " +
                            std::to_string(t.names.size()) + " columns: \"" + s + "\"");
        std::vector<double> row(cells.size());
        for (std::size_t c = 0; c < cells.size(); ++c)
            if (!parse_number(cells[c], row[c]))
                throw PostError(file.string() + ":" + std::to_string(lineno) + ": column " +
                                t.names[c] + ": \"" + cells[c] + "\" is not a number");
        t.rows.push_back(std::move(row));
    }
    if (t.names.empty())
        throw PostError(file.string() + ": no header line and no data (empty CSV file)");
    if (t.rows.empty())
        throw PostError(file.string() + ": a header but no data rows");
    return t;
}

std::string to_csv(const Table& t) {
    std::ostringstream o;
    for (const auto& c : t.comments)
        o << "# " << c << '\n';
    for (std::size_t i = 0; i < t.names.size(); ++i)
        o << (i ? "," : "") << t.names[i];
    o << '\n';
    for (const auto& r : t.rows) {
        for (std::size_t i = 0; i < r.size(); ++i)
            o << (i ? "," : "") << fmt(r[i]);
        o << '\n';
    }
    return o.str();
}

void write_atomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    if (!fs::is_directory(dir))
        throw PostError(target.string() + ": cannot write, folder " + dir.string() +
                        " does not exist");
    try {
        io::write_atomically(target, write);
    } catch (const io::WriteError& e) {
        throw PostError(target.string() + ": cannot write (" + e.what() + ")");
    }
}

void write_all_atomically(const std::vector<PendingFile>& files) {
    for (const PendingFile& f : files) {
        const fs::path dir = f.target.has_parent_path() ? f.target.parent_path() : ".";
        if (!fs::is_directory(dir))
            throw PostError(f.target.string() + ": cannot write, folder " + dir.string() +
                            " does not exist");
        if (fs::exists(f.target) && !fs::is_regular_file(f.target))
            throw PostError(f.target.string() +
                            ": cannot write, it exists and is not a file (a folder?)");
    }
    try {
        io::write_all_atomically(files);
    } catch (const io::WriteError& e) {
        throw PostError(std::string("cannot write: ") + e.what());
    }
}

void write_text_atomically(const fs::path& target, const std::string& text) {
    write_atomically(target, [&](const fs::path& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.close();
        if (!out)
            throw PostError(target.string() + ": cannot write (disk full or not writable?)");
    });
}

void write_table(const fs::path& file, const Table& t) {
    if (file.empty() || file == "-") {
        std::cout << to_csv(t) << std::flush;
        return;
    }
    write_text_atomically(file, to_csv(t));
}

} // namespace sedisph::post
