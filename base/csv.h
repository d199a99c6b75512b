// The cells of one line of a comma-separated (or other single-character
// separated) text file: the one splitter of the program's CSV readers (gait
// files, damper records, a run's timeseries.csv).
#pragma once

#include <string>
#include <vector>

namespace mrknee {

enum class CellSpace { Keep, Trim };

// Splits `line` at every `sep`. A trailing separator gives a last empty cell,
// so "a,b," has three cells. With CellSpace::Trim, blanks, tabs and a carriage
// return (a file written on Windows) around each cell are dropped.
std::vector<std::string> splitCells(const std::string& line, char sep = ',', CellSpace space = CellSpace::Keep);
// s without the blanks, tabs and carriage returns around it.
std::string trimCell(const std::string& s);

}  // namespace mrknee
