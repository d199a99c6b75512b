// Importing a gait from a file: CSV, or OpenSim .mot / .sto (e.g. inverse-kinematics output).
#pragma once

#include "gaits/gait_curves.h"

#include <stdexcept>
#include <string>

namespace mrknee::gaits {

// Which columns hold what. The defaults read the shared data's CSVs and OpenSim IK output as is.
struct GaitFileMapping {
    // Phase: the percent column (0..100, 0 = heel strike) when the file has it, else the time column
    // (s; first and last samples taken as consecutive heel strikes). .mot/.sto use the time column.
    std::string percent_column = "gait_percent";
    std::string time_column = "time";
    // CSV angle columns, in degrees.
    std::string thigh_column = "thigh_sagittal_deg";  // thigh from the vertical, forward +
    std::string knee_column = "knee_flexion_deg";
    // .mot/.sto: hip_flexion_<side>, knee_angle_<side>; side "r", "l", or "" = r if present, else l.
    // thigh = hip_flexion + pelvis_column when the file has that column (planar approximation, as in
    // the Camargo README); "" never adds it.
    std::string side;
    std::string pelvis_column = "pelvis_tilt";
    // Knee sign. kAuto: CSV as is (a column of flexion); .mot/.sto negated when the column's mean over the
    // cycle is negative, since gait2392-type models have knee_angle = -flexion (Camargo README:
    // knee_flexion_deg = -knee_angle) while Rajagopal-type models have knee_angle = +flexion; walking's
    // mean flexion (~20-30 deg) is far enough from 0 to tell them apart.
    enum class KneeSign { kAuto, kAsIs, kNegate } knee_sign = KneeSign::kAuto;
    int harmonics = 8;           // Fourier harmonics of the fit (the built-ins use 8)
    double stride_time_s = 0.0;  // for percent files, which carry no time; 0 = unknown
    std::string name;            // "" = the file name
};

// A rejected file. what() reads "<file>:<line>: column '<name>': <problem>" (line and column
// omitted when the problem has none); the parts are also available separately.
class GaitFileError : public std::runtime_error {
public:
    GaitFileError(const std::string& file, int line, const std::string& column, const std::string& problem);
    const std::string& file() const { return file_; }
    int line() const { return line_; }  // 1-based, 0 = none
    const std::string& column() const { return column_; }

private:
    std::string file_;
    int line_;
    std::string column_;
};

// Reads one gait cycle from `path` (.mot / .sto by extension, case-insensitive; anything else CSV) and
// fits it with a FourierSeries of mapping.harmonics harmonics. stride_time_s = the time span (time
// files) or mapping.stride_time_s (percent files). The fit's RMS is in the description.
// .mot/.sto: header up to "endheader"; angles in degrees when it says inDegrees=yes, in radians when
// inDegrees=no or absent (OpenSim's Storage default). Throws GaitFileError for: unreadable or empty
// file, binary bytes, missing columns, ragged rows, unparsable numbers, NaN / inf, time or percent not
// strictly increasing, percent outside 0..100, fewer samples than max(2N+1, 20).
GaitCurves loadGaitFile(const std::string& path, const GaitFileMapping& mapping = {});

}  // namespace mrknee::gaits
