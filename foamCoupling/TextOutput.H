// Small helpers shared by the applications' outputs: numbers for JSON (no NaN or infinity: null),
// files replaced whole (written to a temporary name, then renamed), and wall-clock figures for
// progress lines.
#pragma once

#include "ReplaceFile.H"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>

namespace entrain
{

inline std::string jsonNumber(double value)
{
    if (!std::isfinite(value))
    {
        return "null";
    }
    std::ostringstream os;
    os << std::setprecision(10) << value;
    return os.str();
}

// The number a top-level member of a JSON object has (text: the whole document), parsed as JSON
// (strings with escapes, nested values skipped); NaN if the key is absent, null or not a number.
// Throws std::runtime_error if the text is not a JSON object.
double jsonTopLevelNumber(const std::string& text, const std::string& key);

// Writes content to path + ".writing" and renames it to path; throws std::runtime_error.
using dem::replaceFile;

using Clock = std::chrono::steady_clock;

inline double secondsSince(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// [s] CPU time of this process so far (all its threads).
inline double cpuSeconds()
{
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

// A number with a few significant digits, for progress lines.
inline std::string format(double value, int precision = 4)
{
    std::ostringstream os;
    os.precision(precision);
    os << value;
    return os.str();
}

} // namespace entrain
