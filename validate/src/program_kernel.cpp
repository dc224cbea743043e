// External programs as kernels (program_kernel.hpp): the command checked at load, one run per reference in
// a private temporary directory (posix_spawn, no shell, a timeout), its navigation file read back and
// matched to the reference's epochs by time.
#include "strapbench/validate/program_kernel.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include "strapbench/io/error.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/number_text.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/record_score.hpp"

extern char** environ;

namespace strapbench::validate {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;)
    out.push_back(w);
  return out;
}

bool is_placeholder(const std::string& name) {
  for (const char* p : {"imu", "init", "out", "rate", "case"})
    if (name == p)
      return true;
  return false;
}

/// Throws unless every {…} in `word` is a known placeholder.
void check_placeholders(const std::string& word, const std::string& what) {
  for (std::size_t at = word.find('{'); at != std::string::npos; at = word.find('{', at + 1)) {
    const std::size_t end = word.find('}', at);
    if (end == std::string::npos)
      throw io::InputError(what + ": '{' without '}' in \"" + word +
                           "\" (placeholders: " + kProgramPlaceholders + ")");
    const std::string name = word.substr(at + 1, end - at - 1);
    if (!is_placeholder(name))
      throw io::InputError(what + ": unknown placeholder {" + name +
                           "} (placeholders: " + kProgramPlaceholders + ")");
  }
}

bool executable_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

/// `word` as a path to an executable: as given when it holds a '/', else the first in PATH.
std::string resolve_command(const std::string& word, const std::string& what) {
  if (word.find('{') != std::string::npos)
    throw io::InputError(what + ": the command itself cannot be a placeholder (\"" + word + "\")");
  if (word.find('/') != std::string::npos) {
    if (!executable_file(word))
      throw io::InputError(what + ": " + word + " is not an executable file");
    return word;
  }
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + word;
    if (executable_file(candidate))
      return candidate;
  }
  throw io::InputError(what + ": command not found in PATH: " + word);
}

std::string shortest(double x) {
  char buf[io::kMaxDoubleChars];
  return std::string(buf, io::format_shortest(buf, x));
}

/// Letters, digits, '-' and '.' kept, every other character '_': safe in a file name and an argument.
std::string file_safe(const std::string& s) {
  std::string o = s;
  for (char& c : o)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.')
      c = '_';
  return o;
}

/// {case}: motion, parameters (if any) and IMU rate, e.g. "coning_400Hz".
std::string case_name(const Reference& ref) {
  return file_safe(ref.motion + (ref.params.empty() ? "" : "_" + ref.params)) + "_" + shortest(ref.rate) +
         "Hz";
}

std::string substitute(std::string word, const std::vector<std::pair<std::string, std::string>>& values) {
  for (const auto& [key, value] : values)
    for (std::size_t at = word.find(key); at != std::string::npos; at = word.find(key, at + value.size()))
      word.replace(at, key.size(), value);
  return word;
}

/// A fresh directory of its own (mkdtemp: unique across threads and processes).
std::string make_run_dir(const std::string& name) {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern =
      std::string(tmp && *tmp ? tmp : "/tmp") + "/strapbench-" + file_safe(name) + "-XXXXXX";
  if (::mkdtemp(pattern.data()) == nullptr)
    return "";
  return pattern;
}

void write_inputs(const Reference& ref, const std::string& imu, const std::string& init) {
  std::vector<io::ImuRecord> records(ref.samples.size());
  for (std::size_t k = 0; k < records.size(); ++k)
    records[k] = {ref.t[k + 1], ref.samples[k].dtheta, ref.samples[k].dvel};
  io::write_imu_file(imu, records);
  io::write_nav_file(init, {ref.initial_record});
}

/// How the child ended.
struct ChildEnd {
  std::string problem;  ///< empty: exit status 0 in time
  double cpu_seconds = 0;
};

/// "KILL", "SEGV", …: thread-safe, unlike strsignal.
std::string sigabbrev_or_number(int sig) {
  const char* a = sigabbrev_np(sig);
  return a ? a : std::to_string(sig);
}

double seconds_of(const timeval& t) {
  return double(t.tv_sec) + 1e-6 * double(t.tv_usec);
}

ChildEnd run_child(const std::vector<std::string>& argv, const std::string& dir, double timeout_s) {
  std::vector<char*> args;
  for (const std::string& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  const std::string out = dir + "/stdout.txt", err = dir + "/stderr.txt";
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);  // its own group: a timeout kills its children too
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &fa, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  if (rc != 0)
    return {"could not be started: " + std::string(std::strerror(rc)), 0};
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  auto pause = std::chrono::microseconds(200);
  int status = 0;
  rusage ru{};
  bool timed_out = false;
  for (;;) {
    const pid_t got = ::wait4(pid, &status, WNOHANG, &ru);
    if (got == pid)
      break;
    if (got < 0 && errno != EINTR)
      return {"lost: waiting for it failed: " + std::string(std::strerror(errno)), 0};
    if (Clock::now() > deadline) {
      ::kill(-pid, SIGKILL);
      while (::wait4(pid, &status, 0, &ru) < 0 && errno == EINTR) {
      }
      timed_out = true;
      break;
    }
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(20000));
  }
  ChildEnd end{"", seconds_of(ru.ru_utime) + seconds_of(ru.ru_stime)};
  if (timed_out)
    end.problem = "timed out after " + shortest(timeout_s) + " s (killed)";
  else if (WIFSIGNALED(status))
    end.problem = "killed by signal " + std::to_string(WTERMSIG(status)) + " (SIG" +
                  sigabbrev_or_number(WTERMSIG(status)) + ")";
  else if (WEXITSTATUS(status) == 127)
    end.problem = "exit status 127 (not started, or a command it ran was not found)";
  else if (WEXITSTATUS(status) != 0)
    end.problem = "exit status " + std::to_string(WEXITSTATUS(status));
  return end;
}

std::string file_text(const std::string& path, bool& exists) {
  std::ifstream in(path, std::ios::binary);
  exists = bool(in);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The last non-empty line of the program's stderr, shortened: the likeliest reason it gives.
std::string stderr_tail(const std::string& dir) {
  bool exists = false;
  std::string text = file_text(dir + "/stderr.txt", exists);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' '))
    text.pop_back();
  if (text.empty())
    return "";
  std::string line = text.substr(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
  if (line.size() > 200)
    line = line.substr(0, 200) + "...";
  return "; its stderr ends: \"" + line + "\"";
}

/// The line an io reader's message "{out}:LINE: …" names (0 if none).
std::size_t line_of(const std::string& message) {
  const std::string key = "{out}:";
  const std::size_t at = message.find(key);
  return at == std::string::npos ? 0
                                 : std::size_t(std::strtoul(message.c_str() + at + key.size(), nullptr, 10));
}

/// The offset of line n (from 1) of `text`; npos when it has fewer lines.
std::size_t line_start(const std::string& text, std::size_t n) {
  std::size_t at = 0;
  for (std::size_t line = 1; line < n && at != std::string::npos; ++line) {
    at = text.find('\n', at);
    if (at != std::string::npos)
      ++at;
  }
  return at;
}

/// The output file read and scored. An unreadable line (garbage, NaN, a latitude past ±90°) ends the
/// records: the epochs before it are scored, and the run fails at the first one it stands for, as a
/// catalogue kernel's run that diverges there.
NavMetrics read_and_score(const std::string& path, const Reference& ref, std::size_t N, int series_points) {
  bool exists = false;
  const std::string text = file_text(path, exists);
  if (!exists)
    return failed_run(ref.t[0], "wrote no {out}");
  std::vector<io::NavRecord> recs;
  std::string unread;
  try {
    recs = io::parse_nav_text(text, "{out}");
  } catch (const io::InputError& e) {
    unread = std::string("unreadable output: ") + e.what();
    const std::size_t bad = line_of(e.what());
    const std::size_t cut = bad > 1 ? line_start(text, bad) : std::string::npos;
    try {
      if (cut != std::string::npos)
        recs = io::parse_nav_text(std::string_view(text).substr(0, cut), "{out}");
    } catch (const io::InputError&) {
      recs.clear();  // the lines before it do not read on their own either (another column count)
    }
  }
  if (recs.empty())
    return failed_run(ref.t[0], unread.empty() ? "wrote no epoch to {out}" : unread);
  return score_records(recs, ref, N, series_points, unread);
}

struct Loaded {
  ProgramSpec spec;
  std::string description;
  KernelInfo info;
};

}  // namespace

ProgramSpec parse_program(const std::string& text, const std::string& option) {
  const std::size_t eq = text.find('=');
  const std::string what = option + " " + text;
  if (eq == std::string::npos)
    throw io::InputError(what + ": give NAME=COMMAND");
  ProgramSpec p;
  p.name = text.substr(0, eq);
  p.command = text.substr(eq + 1);
  if (p.name.empty())
    throw io::InputError(what + ": empty NAME (give NAME=COMMAND)");
  if (p.name.find_first_of(" \t,") != std::string::npos)
    throw io::InputError(what + ": NAME holds a space or a comma");
  p.argv = split_words(p.command);
  if (p.argv.empty())
    throw io::InputError(what + ": empty COMMAND (give NAME=COMMAND)");
  for (const std::string& w : p.argv)
    check_placeholders(w, what);
  p.argv[0] = resolve_command(p.argv[0], what);
  return p;
}

ProgramRun run_program(const ProgramSpec& p, const Reference& ref, int series_points) {
  ProgramRun r;
  const std::string dir = make_run_dir(p.name);
  if (dir.empty()) {
    r.nav = failed_run(ref.t[0], std::string("no temporary directory: ") + std::strerror(errno));
    return r;
  }
  const std::string imu = dir + "/imu.txt", init = dir + "/init.txt", out = dir + "/out.txt";
  try {
    write_inputs(ref, imu, init);
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove_all(dir, ec);
    r.nav = failed_run(ref.t[0], std::string("its inputs could not be written: ") + e.what());
    return r;
  }
  const std::vector<std::pair<std::string, std::string>> values = {{"{imu}", imu},
                                                                   {"{init}", init},
                                                                   {"{out}", out},
                                                                   {"{rate}", shortest(ref.rate)},
                                                                   {"{case}", case_name(ref)}};
  std::vector<std::string> argv;
  for (const std::string& w : p.argv)
    argv.push_back(substitute(w, values));
  const ChildEnd end = run_child(argv, dir, p.timeout_s);
  r.cpu_seconds = end.cpu_seconds;
  r.completed = end.problem.empty();
  r.nav = r.completed ? read_and_score(out, ref, std::size_t(p.samples), series_points)
                      : failed_run(ref.t[0], end.problem + stderr_tail(dir));
  std::error_code ec;
  if (r.nav.problem.empty())
    fs::remove_all(dir, ec);
  else  // kept for the user: its inputs, output, stdout and stderr
    r.nav.problem += " (" + case_name(ref) + "; files kept in " + dir + ")";
  return r;
}

void load_program(const ProgramSpec& p) {
  static std::deque<Loaded> loaded;  // the programs' metadata, at stable addresses
  Loaded& l = loaded.emplace_back(Loaded{p, "external program: " + p.command, {}});
  l.info = {.name = l.spec.name,
            .description = l.description,
            .source = "--program",
            .coning_order = -1,  // not declared: no order row compares with it
            .sculling_order = -1,
            .samples = l.spec.samples,
            .max_phi = std::numeric_limits<double>::infinity(),
            .pole_distance_m = KernelInfo::kNedPoleDistance};
  const ProgramSpec& spec = l.spec;
  KernelEntry e{.info = &l.info,
                .kind = KernelKind::program,
                .origin = spec.command,
                .rotation_exact = false,
                .nav = [&spec](const Reference& ref,
                               int series_points) { return run_program(spec, ref, series_points).nav; },
                .nav_lanes = {},
                .algorithm = {},
                .census = {},
                .has_census = false,
                .time_scalar_ns =
                    [&spec](const Reference& ref, int repeats) {
                      return best_ns_per_update(ref, std::size_t(spec.samples), repeats, [&] {
                        const ProgramRun r = run_program(spec, ref, 0);
                        return r.completed ? r.cpu_seconds : std::numeric_limits<double>::quiet_NaN();
                      });
                    },
                .time_batch_ns = {},
                .run = {}};  // not for mechanize: a program reads whole files
  try {
    add_kernel(std::move(e));
  } catch (...) {
    loaded.pop_back();
    throw;
  }
}

namespace {

/// "NAME=N" of --program-samples: N in 1..1024 for a NAME among `programs`.
std::pair<std::string, int> parse_samples(const std::string& text, const std::vector<ProgramSpec>& programs) {
  const std::string what = "--program-samples " + text;
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw io::InputError(what + ": give NAME=N");
  const std::string name = text.substr(0, eq), n = text.substr(eq + 1);
  int v = 0;
  const auto [end, ec] = std::from_chars(n.data(), n.data() + n.size(), v);
  if (ec != std::errc() || end != n.data() + n.size() || v < 1 || v > 1024)
    throw io::InputError(what + ": N must be a whole number from 1 to 1024");
  for (const ProgramSpec& p : programs)
    if (p.name == name)
      return {name, v};
  throw io::InputError(what + ": no --program named '" + name + "'");
}

}  // namespace

void load_programs(const std::vector<std::string>& texts, double timeout_s,
                   const std::vector<std::string>& samples) {
  if (!(timeout_s > 0))
    throw io::InputError("--program-timeout: must be > 0 s");
  std::vector<ProgramSpec> programs;
  for (const std::string& t : texts) {
    programs.push_back(parse_program(t));
    programs.back().timeout_s = timeout_s;
  }
  for (const std::string& t : samples) {
    const auto [name, n] = parse_samples(t, programs);
    for (ProgramSpec& p : programs)
      if (p.name == name)
        p.samples = n;
  }
  for (const ProgramSpec& p : programs)
    load_program(p);
}

}  // namespace strapbench::validate
