// Tokenising gait files (CSV, OpenSim .mot/.sto) into a TextTable, with located errors.
#include "base/csv.h"
#include "gaits/gait_file_detail.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace mrknee::gaits {

namespace {
std::string describe(const std::string& file, int line, const std::string& column, const std::string& problem) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    s += ": ";
    if (!column.empty()) s += "column '" + column + "': ";
    return s + problem;
}
}  // namespace

GaitFileError::GaitFileError(const std::string& file, int line, const std::string& column, const std::string& problem)
    : std::runtime_error(describe(file, line, column, problem)), file_(file), line_(line), column_(column) {}

namespace detail {

namespace {

// The file's lines. Rejects unreadable, empty and binary files: text gait files hold no control bytes
// other than tab / CR / LF, and any binary format (xlsx, .mat, .c3d) has NULs or others early on.
std::vector<std::string> readLines(const std::string& path) {
    // A directory opens as a stream on Linux and fails only on reading, with the
    // library's "basic_filebuf::underflow error": name it first.
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw GaitFileError(path, 0, "", "is a directory, not a gait file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw GaitFileError(path, 0, "", "cannot open the file");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw GaitFileError(path, 1, "", "the file is empty");
    std::vector<std::string> lines(1);
    for (char ch : text) {
        const unsigned char c = static_cast<unsigned char>(ch);
        if (c == '\n') {
            lines.emplace_back();
            continue;
        }
        if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "binary data (byte 0x%02x at character %zu), not a text gait file", c,
                          lines.back().size() + 1);
            throw GaitFileError(path, static_cast<int>(lines.size()), "", buf);
        }
        lines.back() += ch;
    }
    return lines;
}

std::vector<std::string> splitWhite(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream ss(line);
    for (std::string c; ss >> c;) out.push_back(c);
    return out;
}

std::string unquote(const std::string& s) {
    return s.size() >= 2 && s.front() == '"' && s.back() == '"' ? s.substr(1, s.size() - 2) : s;
}

void addRow(TextTable& t, std::vector<std::string> cells, int line) {
    if (cells.size() != t.header.size())
        throw GaitFileError(t.file, line, "",
                            std::to_string(cells.size()) + " cells but the header (line " +
                                std::to_string(t.header_line) + ") has " + std::to_string(t.header.size()) + " columns");
    t.rows.push_back(std::move(cells));
    t.row_lines.push_back(line);
}

}  // namespace

int TextTable::index(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return static_cast<int>(i);
    return -1;
}

void TextTable::missing(const std::string& name) const {
    std::string have;
    for (const auto& h : header) have += (have.empty() ? "" : ", ") + h;
    throw GaitFileError(file, header_line, name, "missing column (the header has: " + have + ")");
}

std::vector<double> TextTable::numbers(const std::string& name) const {
    const int c = index(name);
    if (c < 0) missing(name);
    std::vector<double> v;
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const std::string& cell = rows[r][static_cast<std::size_t>(c)];
        if (cell.empty()) throw GaitFileError(file, row_lines[r], name, "empty cell (column " + std::to_string(c + 1) + ")");
        char* end = nullptr;
        errno = 0;
        const double x = std::strtod(cell.c_str(), &end);
        if (end == cell.c_str() || *end != '\0')
            throw GaitFileError(file, row_lines[r], name,
                                "not a number: '" + cell + "' (column " + std::to_string(c + 1) + ")");
        if (!std::isfinite(x))
            throw GaitFileError(file, row_lines[r], name,
                                "non-finite value '" + cell + "' (column " + std::to_string(c + 1) + ")");
        v.push_back(x);
    }
    return v;
}

TextTable parseCsv(const std::string& path) {
    const std::vector<std::string> lines = readLines(path);
    TextTable t;
    t.file = path;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string s = trimCell(lines[i]);
        if (s.empty() || s[0] == '#') continue;  // blank and comment lines
        const int line = static_cast<int>(i + 1);
        std::vector<std::string> cells = splitCells(s, ',', CellSpace::Trim);
        if (t.header.empty()) {
            for (auto& c : cells) c = unquote(c);
            t.header = std::move(cells);
            t.header_line = line;
        } else {
            addRow(t, std::move(cells), line);
        }
    }
    return t;
}

TextTable parseOpenSim(const std::string& path) {
    const std::vector<std::string> lines = readLines(path);
    TextTable t;
    t.file = path;
    t.in_degrees = false;  // OpenSim Storage::setNull(): _inDegrees = false unless the header says yes
    std::size_t i = 0;
    for (; i < lines.size(); ++i) {
        const std::string s = trimCell(lines[i]);
        if (s == "endheader") break;
        const auto eq = s.find('=');
        if (eq != std::string::npos && trimCell(s.substr(0, eq)) == "inDegrees") {
            const std::string v = trimCell(s.substr(eq + 1));
            if (v != "yes" && v != "no")
                throw GaitFileError(path, static_cast<int>(i + 1), "", "inDegrees must be yes or no, got '" + v + "'");
            t.in_degrees = v == "yes";
        }
    }
    if (i == lines.size()) throw GaitFileError(path, static_cast<int>(lines.size()), "", "no 'endheader' line");
    for (++i; i < lines.size(); ++i) {
        std::vector<std::string> cells = splitWhite(lines[i]);
        if (cells.empty()) continue;
        const int line = static_cast<int>(i + 1);
        if (t.header.empty()) {
            t.header = std::move(cells);
            t.header_line = line;
        } else {
            addRow(t, std::move(cells), line);
        }
    }
    if (t.header.empty()) throw GaitFileError(path, static_cast<int>(lines.size()), "", "no column labels after endheader");
    return t;
}

}  // namespace detail
}  // namespace mrknee::gaits
