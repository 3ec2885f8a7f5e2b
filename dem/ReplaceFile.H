// Replacing a file whole: the content goes to path + ".writing", which is then renamed to path, so
// that a reader never sees a half-written file (DESIGN §8). Used by every writer of the project.
#pragma once

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace dem
{

// Throws std::runtime_error naming the file when it cannot be written or renamed.
inline void replaceFile(const std::string& path, const std::string& content, bool binary = false)
{
    const std::string temporary = path + ".writing";
    {
        std::ofstream out(temporary, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
        out.write(content.data(), static_cast<std::streamsize>(content.size()));
        if (!out)
        {
            throw std::runtime_error(temporary + ": could not be written");
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0)
    {
        throw std::runtime_error(path + ": could not be renamed from " + temporary);
    }
}

} // namespace dem
