// A reader of one member of a JSON object: enough of JSON's grammar to find a top-level key
// whatever the layout, the order of the members or the strings before it (TextOutput.H).
#include "TextOutput.H"

#include <cctype>
#include <cstdlib>
#include <limits>

namespace entrain
{

namespace
{

class Scanner
{
public:
    explicit Scanner(const std::string& text) : s_(text) {}

    void skipSpace()
    {
        while (at_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[at_])))
        {
            ++at_;
        }
    }
    bool accept(char c)
    {
        skipSpace();
        if (at_ < s_.size() && s_[at_] == c)
        {
            ++at_;
            return true;
        }
        return false;
    }
    void expect(char c)
    {
        if (!accept(c))
        {
            fail(std::string("expected '") + c + "'");
        }
    }
    std::string string()
    {
        expect('"');
        std::string out;
        while (at_ < s_.size() && s_[at_] != '"')
        {
            if (s_[at_] == '\\')
            {
                ++at_; // the escaped character (a \uXXXX's digits are kept as they are)
            }
            if (at_ < s_.size())
            {
                out += s_[at_++];
            }
        }
        expect('"');
        return out;
    }
    // The value here as a number (NaN if it is not one), the value skipped in any case.
    double value()
    {
        skipSpace();
        if (at_ >= s_.size())
        {
            fail("a value is missing");
        }
        const char c = s_[at_];
        if (c == '"')
        {
            string();
        }
        else if (c == '{' || c == '[')
        {
            skipNested();
        }
        else if (c == '-' || std::isdigit(static_cast<unsigned char>(c)))
        {
            const char* start = s_.c_str() + at_;
            char* end = nullptr;
            const double v = std::strtod(start, &end);
            at_ += static_cast<std::size_t>(end - start);
            return v;
        }
        else
        {
            while (at_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[at_])))
            {
                ++at_; // true, false, null
            }
        }
        return std::numeric_limits<double>::quiet_NaN();
    }

private:
    const std::string& s_;
    std::size_t at_ = 0;

    void skipNested()
    {
        int depth = 0;
        do
        {
            const char c = s_[at_];
            if (c == '"')
            {
                string();
                continue;
            }
            depth += (c == '{' || c == '[') - (c == '}' || c == ']');
            ++at_;
        } while (depth > 0 && at_ < s_.size());
    }
    [[noreturn]] void fail(const std::string& what) const
    {
        throw std::runtime_error("not a JSON object: " + what + " at character " +
                                 std::to_string(at_));
    }
};

} // namespace

double jsonTopLevelNumber(const std::string& text, const std::string& key)
{
    Scanner in(text);
    double found = std::numeric_limits<double>::quiet_NaN();
    in.expect('{');
    if (in.accept('}'))
    {
        return found;
    }
    do
    {
        const std::string name = in.string();
        in.expect(':');
        const double v = in.value();
        if (name == key)
        {
            found = v;
        }
    } while (in.accept(','));
    in.expect('}');
    return found;
}

} // namespace entrain
