// Command-line support shared by the example programs: strict number parsing that names the
// bad option, and the check of every output path before any computation.

#ifndef SSP_EXAMPLES_COMMAND_LINE_H
#define SSP_EXAMPLES_COMMAND_LINE_H

#include <CGAL/Shear_seamless_parameterization/IO/write_text_file.h>
#include <CGAL/Shear_seamless_parameterization/reuse_freed_memory.h>

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <new>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <sys/stat.h>

namespace ssp_cli {

/// A bad command line: the message names the option and what is wrong.
struct Usage_error : std::runtime_error
{
  explicit Usage_error(const std::string& what) : std::runtime_error(what) {}
};

inline std::string number_range(double lo, double hi)
{
  auto text = [](double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if(!s.empty() && s.back() == '.') s.pop_back();
    return s;
  };
  return "[" + text(lo) + ", " + text(hi) + "]";
}

/// runs a program's `run(argc, argv)`; an exception ends it with a sentence and exit code 1
/// instead of an abort
inline int run_guarded(int (*run)(int, char**), int argc, char** argv)
{
  // freed Hessians and factors are kept for the next allocation (see the header)
  CGAL::Shear_seamless_parameterization::reuse_freed_memory();
  try
  {
    return run(argc, argv);
  }
  catch(const std::bad_alloc&)
  {
    std::fprintf(stderr, "error: out of memory\n");
  }
  catch(const std::exception& e)
  {
    std::fprintf(stderr, "error: unexpected failure: %s\n", e.what());
  }
  return EXIT_FAILURE;
}

/// The arguments of a program, one at a time: options with their values and one input.
class Arguments
{
public:
  Arguments(int argc, char** argv) : argc_(argc), argv_(argv) {}
  /// moves to the next argument; false after the last
  bool next() { return ++i_ < argc_ && (current_ = argv_[i_], true); }
  /// the current argument
  const std::string& current() const { return current_; }
  /// the argument after the current option, its value
  std::string value()
  {
    if(i_ + 1 >= argc_) throw Usage_error(current_ + " needs a value");
    return argv_[++i_];
  }
  /// the current argument as the program's one input (or an unknown option: a Usage_error)
  void take_input(std::string& input)
  {
    if(!current_.empty() && current_[0] == '-') throw Usage_error("unknown option " + current_);
    if(have_input_) throw Usage_error("two inputs given: '" + input + "' and '" + current_ + "'");
    input = current_;
    have_input_ = true;
  }

private:
  int argc_;
  char** argv_;
  int i_ = 0;
  std::string current_;
  bool have_input_ = false;
};

/// the whole of `text` as a finite number in [lo, hi], or a Usage_error naming `option`
inline double parse_double(const std::string& option, const std::string& text, double lo, double hi)
{
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if(text.empty() || end != text.c_str() + text.size() || std::isspace(static_cast<unsigned char>(text[0])))
    throw Usage_error(option + ": '" + text + "' is not a number");
  if(!std::isfinite(v) || errno == ERANGE)
    throw Usage_error(option + ": '" + text + "' is not a finite number");
  if(v < lo || v > hi) throw Usage_error(option + ": " + text + " is out of range " + number_range(lo, hi));
  return v;
}

/// the whole of `text` as an integer in [lo, hi], or a Usage_error naming `option`
inline long long parse_integer(const std::string& option, const std::string& text, long long lo, long long hi)
{
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if(text.empty() || end != text.c_str() + text.size() || std::isspace(static_cast<unsigned char>(text[0])))
    throw Usage_error(option + ": '" + text + "' is not an integer");
  if(errno == ERANGE || v < lo || v > hi)
    throw Usage_error(option + ": " + text + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

/// A comma-separated list of `count` numbers (one of `counts`), each parsed strictly.
inline std::vector<double> parse_list(const std::string& option, const std::string& text,
                                      const std::vector<std::size_t>& counts)
{
  std::vector<double> values;
  std::size_t start = 0;
  while(true)
  {
    const std::size_t comma = text.find(',', start);
    values.push_back(parse_double(option, text.substr(start, comma - start), -1e300, 1e300));
    if(comma == std::string::npos) break;
    start = comma + 1;
  }
  bool ok = false;
  for(std::size_t c : counts) ok = ok || values.size() == c;
  if(!ok) throw Usage_error(option + ": '" + text + "' has " + std::to_string(values.size()) + " numbers");
  return values;
}

// The identity of a path for "same file" checks: device and inode when it exists, else the
// canonical folder and the file name.
inline std::string file_identity(const std::string& path)
{
  struct stat st;
  if(::stat(path.c_str(), &st) == 0) return "inode:" + std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino);
  const std::string folder = CGAL::Shear_seamless_parameterization::internal::parent_folder(path);
  char* real = ::realpath(folder.c_str(), nullptr);
  std::string canonical = real != nullptr ? std::string(real) : folder;
  std::free(real);
  return "path:" + canonical + "/" + CGAL::Shear_seamless_parameterization::internal::file_name(path);
}

/// Output files of a program, by option: checked all at once before any computation.
class Output_files
{
public:
  void add(const std::string& option, const std::string& path)
  {
    if(!path.empty()) outputs_.emplace_back(option, path);
  }
  /// throws a Usage_error naming the option if an output is not writable, is a folder or a
  /// special file, is one of the inputs, or is also another output
  void check(const std::vector<std::string>& inputs) const
  {
    for(std::size_t i = 0; i < outputs_.size(); ++i)
    {
      const auto& o = outputs_[i];
      const std::string problem = CGAL::Shear_seamless_parameterization::output_path_problem(o.second);
      if(!problem.empty()) throw Usage_error(o.first + ": " + problem);
      const std::string id = file_identity(o.second);
      for(const std::string& in : inputs)
        if(file_identity(in) == id)
          throw Usage_error(o.first + ": '" + o.second + "' is the input mesh; it is not overwritten");
      for(std::size_t j = 0; j < i; ++j)
        if(file_identity(outputs_[j].second) == id)
          throw Usage_error(o.first + ": '" + o.second + "' is also the output of " + outputs_[j].first);
    }
  }

private:
  std::vector<std::pair<std::string, std::string>> outputs_;
};

} // namespace ssp_cli

#endif // SSP_EXAMPLES_COMMAND_LINE_H
