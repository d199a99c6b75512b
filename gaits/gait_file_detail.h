// Internal to gait_file*.cpp: the text table both file formats are parsed into.
#pragma once

#include "gaits/gait_file.h"

#include <string>
#include <vector>

namespace mrknee::gaits::detail {

struct TextTable {
    std::string file;
    int header_line = 0;  // 1-based line of the column names
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;  // same width as header
    std::vector<int> row_lines;                  // 1-based line of each row
    bool in_degrees = true;                      // .mot/.sto header's inDegrees

    int index(const std::string& name) const;  // -1 when absent
    // Column `name` as numbers; throws GaitFileError (missing column, unparsable, NaN / inf).
    std::vector<double> numbers(const std::string& name) const;
    [[noreturn]] void missing(const std::string& name) const;
};

TextTable parseCsv(const std::string& path);
TextTable parseOpenSim(const std::string& path);  // .mot / .sto

}  // namespace mrknee::gaits::detail
