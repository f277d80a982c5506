// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Small helpers shared by the sample apps: the command line (strict: unknown flags, malformed
// numbers and values out of range are errors), the checks done before the work starts, file
// formats and timing.

#ifndef TRILATERAL_SAMPLE_UTILS_HPP
#define TRILATERAL_SAMPLE_UTILS_HPP

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <vector>
#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#endif

namespace sample {

//! A mistake on the command line: reported as one line and the usage line, exit code 2.
struct UsageError : std::runtime_error
{
    explicit UsageError(const std::string& what) : std::runtime_error(what) {}
};

//! The allowed values of a numeric flag, and how to say them ("> 0", "in (0, 1]").
struct Range
{
    double lo = -HUGE_VAL, hi = HUGE_VAL;
    bool loOpen = false, hiOpen = false;

    static Range any() { return Range(); }
    static Range greaterThan(double v) { Range r; r.lo = v; r.loOpen = true; return r; }
    static Range atLeast(double v) { Range r; r.lo = v; return r; }
    //! [lo, hi], or with open ends.
    static Range between(double lo, double hi, bool loOpen = false, bool hiOpen = false)
    {
        Range r;
        r.lo = lo; r.hi = hi; r.loOpen = loOpen; r.hiOpen = hiOpen;
        return r;
    }

    bool contains(double v) const
    {
        return std::isfinite(v) && (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
    }
    std::string text() const
    {
        std::ostringstream s;
        if (hi == HUGE_VAL && lo == -HUGE_VAL)
            s << "finite";
        else if (hi == HUGE_VAL)
            s << (loOpen ? "> " : ">= ") << lo;
        else if (lo == -HUGE_VAL)
            s << (hiOpen ? "< " : "<= ") << hi;
        else
            s << "in " << (loOpen ? "(" : "[") << lo << ", " << hi << (hiOpen ? ")" : "]");
        return s.str();
    }
};

/** The command line of a sample, declared with cv::CommandLineParser's keys
("{name alias | default | help}", positional arguments named "@name"), read strictly: a flag
that is not declared, a positional argument too many, a number that does not parse or a value
outside its Range throws UsageError. get<T>() and has() read as cv::CommandLineParser's do, so
that a new flag is one line in the keys and one get<T>() call. */
class ArgParser
{
public:
    ArgParser(int argc, char** argv, const char* keys, const std::string& about, const std::string& usage)
        : argc_(argc), argv_(argv), keys_(keys), about_(about)
    {
        usageLine() = usage;
        parseKeys(keys);
        for (int i = 1; i < argc; i++)
        {
            const std::string a = argv[i];
            if (a.size() > 1 && a[0] == '-' && !std::isdigit((unsigned char)a[1]) && a[1] != '.')
            {
                const size_t start = a.find_first_not_of('-');
                const size_t eq = a.find('=');
                const std::string name = a.substr(start, eq == std::string::npos ? std::string::npos : eq - start);
                const auto it = alias_.find(name);
                if (it == alias_.end())
                    throw UsageError("unknown option '" + a + "'");
                Given& g = flags_[it->second];
                g.given = true;
                g.hasValue = eq != std::string::npos;
                g.value = g.hasValue ? a.substr(eq + 1) : std::string();
                // A flag with a default takes a value, and only as --name=value.
                if (!g.hasValue && !g.defaultValue.empty())
                    throw UsageError(display(it->second) + " needs a value: " + display(it->second) + "=" +
                                     (i + 1 < argc ? std::string(argv[i + 1]) : g.defaultValue));
            }
            else
            {
                if (positional_.size() >= positionalNames_.size())
                    throw UsageError("unexpected argument '" + a + "'");
                positional_.push_back(a);
            }
        }
    }

    //! Prints the help (the keys' descriptions) when --help or -h was given.
    bool helpRequested() const
    {
        if (!has("help"))
            return false;
        cv::CommandLineParser p(argc_, argv_, keys_);
        p.about(about_);
        p.printMessage();
        return true;
    }

    //! Whether a flag was given (for positional arguments: whether they were).
    bool has(const std::string& name) const
    {
        if (!name.empty() && name[0] == '@')
            return positionalIndex(name) < positional_.size();
        const auto it = flags_.find(canonical(name));
        return it != flags_.end() && it->second.given;
    }

    //! The value of a flag or positional argument (its default when not given), as T.
    template<typename T>
    T get(const std::string& name) const
    {
        T v;
        convert(name, text(name), v);
        return v;
    }

    //! A numeric value that must lie in @p range.
    template<typename T>
    T get(const std::string& name, const Range& range) const
    {
        const T v = get<T>(name);
        if (!range.contains((double)v))
            throw UsageError(display(name) + " must be " + range.text() + ", got " + text(name));
        return v;
    }

    //! One of the words in @p choices.
    std::string oneOf(const std::string& name, const std::vector<std::string>& choices) const
    {
        const std::string v = get<std::string>(name);
        if (std::find(choices.begin(), choices.end(), v) != choices.end())
            return v;
        std::string list;
        for (size_t i = 0; i < choices.size(); i++)
            list += (i ? (i + 1 == choices.size() ? " or '" : ", '") : "'") + choices[i] + "'";
        throw UsageError(display(name) + " must be " + list + ", got '" + v + "'");
    }

    //! The usage line of the running sample ("usage: ..."), printed with every UsageError.
    static std::string& usageLine()
    {
        static std::string line;
        return line;
    }

private:
    struct Given
    {
        bool given = false, hasValue = false;
        std::string value, defaultValue;
    };

    void parseKeys(const std::string& keys)
    {
        size_t pos = 0;
        while ((pos = keys.find('{', pos)) != std::string::npos)
        {
            const size_t end = keys.find('}', pos);
            const std::string entry = keys.substr(pos + 1, end - pos - 1);
            pos = end;
            const size_t bar1 = entry.find('|'), bar2 = entry.find('|', bar1 + 1);
            std::istringstream names(entry.substr(0, bar1));
            std::string defaultValue = entry.substr(bar1 + 1, bar2 - bar1 - 1);
            defaultValue.erase(0, defaultValue.find_first_not_of(' '));
            defaultValue.erase(defaultValue.find_last_not_of(' ') + 1);
            std::string first, n;
            names >> first;
            if (first[0] == '@')
            {
                positionalNames_.push_back(first);
                positionalDefaults_.push_back(defaultValue);
                continue;
            }
            flags_[first].defaultValue = defaultValue;
            alias_[first] = first;
            while (names >> n)
                alias_[n] = first;
        }
    }

    size_t positionalIndex(const std::string& name) const
    {
        const auto it = std::find(positionalNames_.begin(), positionalNames_.end(), name);
        CV_Assert(it != positionalNames_.end());   // a name the sample did not declare
        return (size_t)(it - positionalNames_.begin());
    }

    std::string canonical(const std::string& name) const
    {
        const auto it = alias_.find(name);
        CV_Assert(it != alias_.end());             // a name the sample did not declare
        return it->second;
    }

    static std::string display(const std::string& name)
    {
        return name[0] == '@' ? name.substr(1) : "--" + name;
    }

    std::string text(const std::string& name) const
    {
        if (name[0] == '@')
        {
            const size_t i = positionalIndex(name);
            return i < positional_.size() ? positional_[i] : positionalDefaults_[i];
        }
        const Given& g = flags_.at(canonical(name));
        return g.given ? g.value : g.defaultValue;
    }

    void needsValue(const std::string& name) const
    {
        if (name[0] != '@')
        {
            const Given& g = flags_.at(canonical(name));
            if (g.given && !g.hasValue)
                throw UsageError(display(name) + " needs a value: " + display(name) + "=...");
        }
    }

    void convert(const std::string& name, const std::string& s, std::string& v) const
    {
        needsValue(name);
        v = s;
    }
    void convert(const std::string& name, const std::string& s, double& v) const
    {
        needsValue(name);
        char* end = nullptr;
        errno = 0;
        v = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0' || errno == ERANGE)
            throw UsageError(display(name) + " needs a number, got '" + s + "'");
    }
    void convert(const std::string& name, const std::string& s, float& v) const
    {
        double d;
        convert(name, s, d);
        v = (float)d;
    }
    void convert(const std::string& name, const std::string& s, int& v) const
    {
        needsValue(name);
        char* end = nullptr;
        errno = 0;
        const long l = std::strtol(s.c_str(), &end, 10);
        if (s.empty() || *end != '\0' || errno == ERANGE || l < INT_MIN || l > INT_MAX)
            throw UsageError(display(name) + " needs an integer, got '" + s + "'");
        v = (int)l;
    }
    void convert(const std::string& name, const std::string& s, bool& v) const
    {
        if (name[0] != '@' && flags_.at(canonical(name)).given && !flags_.at(canonical(name)).hasValue)
            v = true;   // a bare --flag
        else if (s == "true" || s == "1")
            v = true;
        else if (s == "false" || s == "0" || s.empty())
            v = false;
        else
            throw UsageError(display(name) + " takes no value, or true/false; got '" + s + "'");
    }

    int argc_;
    char** argv_;
    const char* keys_;
    std::string about_;
    std::map<std::string, Given> flags_;
    std::map<std::string, std::string> alias_;
    std::vector<std::string> positionalNames_, positionalDefaults_, positional_;
};

//! Splits "a,b,c" at the separator, dropping empty items.
inline std::vector<std::string> split(const std::string& s, char sep)
{
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, sep))
        if (!item.empty())
            out.push_back(item);
    return out;
}

//! The extension of a file name, lower case, without the dot.
inline std::string lowerExtension(const std::string& path)
{
    const size_t dot = path.find_last_of('.');
    const size_t slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        return std::string();
    std::string ext = path.substr(dot + 1);
    for (char& c : ext)
        c = (char)std::tolower((unsigned char)c);
    return ext;
}

//! Whether cv::imwrite keeps floating-point data in this file format.
inline bool formatHoldsFloat(const std::string& path)
{
    const std::string e = lowerExtension(path);
    return e == "exr" || e == "hdr" || e == "pic" || e == "tif" || e == "tiff" || e == "pfm";
}

/** Checks, before any work, that @p path can be written: its folder exists and is writeable, and
an existing file is writeable. Leaves the file system as it was. Throws std::runtime_error
naming the path and the reason. */
inline void checkWritable(const std::string& path, const std::string& what = "output")
{
    struct stat st;
    const bool existed = ::stat(path.c_str(), &st) == 0;
    if (existed && S_ISDIR(st.st_mode))
        throw std::runtime_error("cannot write the " + what + " " + path + ": it is a folder");
    std::FILE* f = std::fopen(path.c_str(), existed ? "r+" : "w");
    if (!f)
        throw std::runtime_error("cannot write the " + what + " " + path + ": " + std::strerror(errno));
    std::fclose(f);
    if (!existed)
        std::remove(path.c_str());
}

//! Page faults (minor: no disk read) of the process so far; -1 where getrusage() is missing.
inline long minorPageFaults()
{
#if defined(__unix__) || defined(__APPLE__)
    struct rusage u;
    if (getrusage(RUSAGE_SELF, &u) == 0)
        return u.ru_minflt;
#endif
    return -1;
}

//! Median wall-clock time of `repeat` runs of f, in milliseconds.
template<typename F>
double medianTimeMs(F f, int repeat)
{
    std::vector<double> t;
    for (int i = 0; i < std::max(1, repeat); i++)
    {
        const int64 t0 = cv::getTickCount();
        f();
        t.push_back((cv::getTickCount() - t0) * 1000.0 / cv::getTickFrequency());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

/** Runs a sample's main body: OpenEXR reading enabled (Debian's OpenCV reads it only when asked
to); a UsageError printed as one line and the usage line (exit code 2), any other exception as
one line (exit code 1; for a cv::Exception the first line of its message, without the source
location and the CV_Check details). */
inline int runMain(int argc, char** argv, int (*run)(int, char**))
{
    setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 0);
    try
    {
        return run(argc, argv);
    }
    catch (const UsageError& e)
    {
        std::cerr << "error: " << e.what() << "\n";
        if (!ArgParser::usageLine().empty())
            std::cerr << "usage: " << ArgParser::usageLine() << "  (--help lists the options)\n";
        return 2;
    }
    catch (const cv::Exception& e)
    {
        // The first line: a CV_Check message goes on with the expression and its values.
        std::string message = e.err.substr(0, e.err.find('\n'));
        if (!message.empty() && message.back() == ':')
            message.pop_back();
        std::cerr << "error: " << (message.empty() ? e.what() : message) << "\n";
        return 1;
    }
    catch (const std::bad_alloc&)
    {
        std::cerr << "error: out of memory\n";
        return 1;
    }
    catch (const std::exception& e)
    {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}

} // namespace sample

#endif
