// The subcommands' command lines (options.hpp): CLI11 with strapbench's help layout and error messages.
#include "options.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include "strapbench/earth/gravity_model.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/record_checks.hpp"

namespace strapbench::cli {

namespace {

constexpr std::size_t kHelpWidth = 110;  ///< the help's lines, at most (a longer word stays whole)
constexpr std::size_t kHelpIndent = 22;  ///< where the options' descriptions begin

/// `text` wrapped at kHelpWidth, its first line after `lead` (padded to kHelpIndent), the next ones indented
/// to kHelpIndent; a '\n' in `text` starts a new line.
std::string wrap(std::string lead, const std::string& text) {
  if (text.empty())
    return lead + "\n";
  if (lead.size() + 2 > kHelpIndent)
    lead += "  ";
  lead.resize(std::max(lead.size(), kHelpIndent), ' ');
  std::string out = lead, line = lead;
  std::istringstream paragraphs(text);
  bool first_paragraph = true;
  for (std::string paragraph; std::getline(paragraphs, paragraph);) {
    if (!first_paragraph) {
      out += "\n" + std::string(kHelpIndent, ' ');
      line = std::string(kHelpIndent, ' ');
    }
    first_paragraph = false;
    std::istringstream words(paragraph);
    bool line_empty = true;
    for (std::string word; words >> word;) {
      if (!line_empty && line.size() + 1 + word.size() > kHelpWidth) {
        out += "\n" + std::string(kHelpIndent, ' ');
        line = std::string(kHelpIndent, ' ');
        line_empty = true;
      }
      const std::string piece = (line_empty ? "" : " ") + word;
      out += piece, line += piece;
      line_empty = false;
    }
  }
  return out + "\n";
}

/// The help of a subcommand: "usage: …" first, its description, its options by group, its footer.
class HelpFormatter : public CLI::FormatterBase {
 public:
  explicit HelpFormatter(std::string usage) : usage_(std::move(usage)) {}
  std::string make_help(const CLI::App* app, std::string, CLI::AppFormatMode) const override {
    std::string out = "usage: " + usage_ + "\n";
    if (!app->get_description().empty())
      out += "\n" + app->get_description() + "\n";
    for (const std::string& group : app->get_groups()) {
      const auto opts = app->get_options([&](const CLI::Option* o) { return o->get_group() == group; });
      if (group.empty() || opts.empty())
        continue;
      out += "\n" + group + ":\n";
      for (const CLI::Option* o : opts)
        out += option_line(o);
    }
    if (!app->get_footer().empty())
      out += "\n" + app->get_footer();
    return out;
  }

 private:
  static std::string option_line(const CLI::Option* o) {
    std::string names = o->get_positional() ? o->get_name(true, false) : o->get_name(false, true);
    for (auto at = names.find(','); at != std::string::npos; at = names.find(',', at + 2))
      names.replace(at, 1, ", ");
    std::string lead = "  " + names;
    std::string text = o->get_description();
    if (o->get_type_size() != 0 && !o->get_positional()) {
      lead += " " + o->get_type_name();
      if (!o->get_default_str().empty())
        text += " (default " + o->get_default_str() + ")";
    }
    return wrap(lead, text);
  }
  std::string usage_;
};

/// The message of a word CLI11 found no place for: an unknown option, a long option with one dash, or a
/// stray word.
std::string stray_message(const std::vector<std::string>& rest) {
  for (const std::string& w : rest) {
    if (w == "--")
      continue;
    if (w.rfind("--", 0) == 0)
      return "unknown option " + w.substr(0, w.find('='));
    double number = 0;
    const bool is_number = std::from_chars(w.data(), w.data() + w.size(), number).ptr == w.data() + w.size();
    if (w.size() > 1 && w[0] == '-' && !is_number)
      return "unknown option " + w + " (long options take two dashes: -" + w + ")";
    return "unexpected argument '" + w + "'";
  }
  return "unexpected arguments";
}

/// The first required option not given, as the message names it.
std::string missing_message(const CLI::App& app, const CLI::RequiredError& e) {
  for (const CLI::Option* o : app.get_options())
    if (o->get_required() && o->count() == 0)
      return "missing option " + o->get_name();
  return e.what();
}

/// InputError "option --x given twice" for the first option given more than once (flags included), but
/// those meant to repeat (--plugin).
void refuse_repeats(const CLI::App& app) {
  for (const CLI::Option* o : app.get_options())
    if (o->count() > 1 && o->get_multi_option_policy() != CLI::MultiOptionPolicy::TakeAll)
      throw io::InputError("option " + o->get_name() + " given twice");
}

}  // namespace

std::unique_ptr<CLI::App> make_app(const std::string& usage, const std::string& footer) {
  auto app = std::make_unique<CLI::App>();
  app->formatter(std::make_shared<HelpFormatter>(usage));
  // Every option at most once; refuse_repeats names the one given twice.
  app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)->group("options");
  app->set_help_flag();
  if (!footer.empty())
    app->footer(footer);
  return app;
}

bool parse(CLI::App& app, int argc, char** argv, int first) {
  app.set_help_flag("-h,--help", "this help")->group("help");  // last in the help
  std::vector<std::string> args;                               // CLI11 takes them last first
  for (int i = argc - 1; i >= first; --i)
    args.emplace_back(argv[i]);
  try {
    app.parse(std::move(args));
  } catch (const CLI::CallForHelp&) {
    return false;
  } catch (const CLI::ExtrasError&) {
    throw io::InputError(stray_message(app.remaining()));
  } catch (const CLI::RequiredError& e) {
    throw io::InputError(missing_message(app, e));
  } catch (const CLI::ArgumentMismatch& e) {  // an option last, without its value
    const std::string m = e.what();
    throw io::InputError(m.find(" missing") != std::string::npos
                             ? "option " + m.substr(0, m.find(':')) + " needs a value"
                             : m);
  } catch (const CLI::ParseError& e) {  // a check's message, after the option's name
    throw io::InputError(e.what());
  }
  refuse_repeats(app);
  return true;
}

std::string help_text(const CLI::App& app) {
  return app.help();
}

int print_help(const CLI::App& app) {
  std::fputs(help_text(app).c_str(), stdout);
  return 0;
}

CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec == std::errc::result_out_of_range)
          return "'" + text + "' is out of range";
        if (ec != std::errc() || end != text.data() + text.size())
          return "'" + text + "' is not a number";
        if (!std::isfinite(v))
          return "'" + text + "' is not finite";
        // CLI11 reads the value back with strtold: in hexadecimal, the very double from_chars read.
        char hex[40];
        std::snprintf(hex, sizeof hex, "%a", v);
        text = hex;
        return {};
      },
      "");
}

CLI::Validator number_above(double low, const std::string& message) {
  return CLI::Validator(
      [low, message](std::string& text) -> std::string {
        return std::strtod(text.c_str(), nullptr) > low ? std::string() : message;
      },
      "");
}

CLI::Validator whole_number(std::uint64_t low, std::uint64_t high) {
  return CLI::Validator(
      [low, high](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || ec != std::errc() || end != text.data() + text.size() || v < low || v > high)
          return "must be a whole number >= " + std::to_string(low) +
                 (high < std::numeric_limits<std::uint64_t>::max() ? " and <= " + std::to_string(high) : "") +
                 ", not '" + text + "'";
        text = std::to_string(v);  // decimal without leading zeros: CLI11 would read "010" as octal
        return {};
      },
      "");
}

CLI::Validator io_check(const std::string& what, void (*reader)(const std::string&, const std::string&)) {
  return CLI::Validator(
      [what, reader](std::string& text) -> std::string {
        try {
          reader(text, what);
        } catch (const io::InputError& e) {
          const std::string m = e.what();
          return m.rfind(what + ": ", 0) == 0 ? m.substr(what.size() + 2) : m;
        }
        return {};
      },
      "");
}

CLI::Validator one_of(const std::vector<std::string>& names) {
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i)
    list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return CLI::Validator(
      [names, list](std::string& text) -> std::string {
        for (const std::string& n : names)
          if (text == n)
            return {};
        return "must be " + list + ", not '" + text + "'";
      },
      "");
}

CLI::Option* add_number(CLI::App& app, const std::string& name, double& to, const std::string& help) {
  return app.add_option(name, to, help)->transform(finite_number())->capture_default_str();
}

CLI::Option* add_number(CLI::App& app, const std::string& name, std::optional<double>& to,
                        const std::string& help) {
  return app
      .add_option_function<double>(
          name, [&to](const double& v) { to = v; }, help)
      ->transform(finite_number());
}

CLI::Option* add_text(CLI::App& app, const std::string& name, std::optional<std::string>& to,
                      const std::string& help) {
  return app.add_option_function<std::string>(
      name, [&to](const std::string& v) { to = v; }, help);
}

CLI::Option* add_read_format(CLI::App& app, const std::string& name, std::string& format,
                             const std::string& help) {
  return app.add_option(name, format, help)
      ->type_name("F")
      ->check(io_check(name,
                       [](const std::string& f, const std::string& what) { io::parse_read_format(f, what); }))
      ->capture_default_str();
}

CLI::Option* add_kernel(CLI::App& app, std::string& kernel, bool with_plugins) {
  if (with_plugins)
    return app
        .add_option("--kernel", kernel,
                    "kernel of the catalogue or of a --plugin (`strapbench kernels [--plugin FILE.so]` lists "
                    "them)")
        ->type_name("NAME")
        ->capture_default_str();
  return app.add_option("--kernel", kernel, "catalogue kernel (`strapbench kernels` lists them)")
      ->type_name("NAME")
      ->check(io_check("--kernel",
                       [](const std::string& k, const std::string& what) { io::require_kernel(k, what); }))
      ->capture_default_str();
}

CLI::Option* add_threads(CLI::App& app, int& threads, int low, const std::string& help) {
  return app.add_option("--threads", threads, help)
      ->type_name("T")
      ->transform(whole_number(std::uint64_t(low), std::uint64_t(std::numeric_limits<int>::max())))
      ->capture_default_str();
}

CLI::Option* add_max_memory(CLI::App& app, std::optional<double>& gb, const std::string& what) {
  return add_number(app, "--max-memory", gb,
                    "refuse " + what + " whose estimated memory exceeds this (default: MemAvailable)")
      ->type_name("GB")
      ->check(number_above(0, "must be positive (GB)"));
}

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty())
      out.push_back(item);
  return out;
}

void ImuOptions::add(CLI::App& app, const std::string& imu_role) {
  const std::string group = "IMU input";
  add_text(app, "--imu", imu,
           "IMU increments: time [s], dtheta_xyz [rad], dvel_xyz [m/s] per line (body FRD); a FILE.npy is "
           "NumPy's binary format, rows x 7 float64 (io/README.md)" +
               imu_role)
      ->type_name("FILE")
      ->group(group);
  app.add_option(
         "--first-sample", first_sample,
         "what the first record is: `interval` (the increments over (t0, t_1], the record's time after "
         "the initial state's, as strapbench's references and PSINS write them) or `history` (the record "
         "lies at t0 and is the previous sample of the first update: its dtheta, dvel seed the "
         "one-plus-previous coning and sculling terms, as KF-GINS-style files are written)")
      ->type_name("C")
      ->check(one_of({"interval", "history"}))
      ->capture_default_str()
      ->group(group);
  add_number(app, "--max-gap", max_gap, "reject intervals longer than X times the median interval")
      ->type_name("X")
      ->check(number_above(1, "must be greater than 1"))
      ->group(group);
  add_number(
      app, "--max-rate-dps", max_rate_dps,
      "reject samples whose |dtheta|/dt exceeds W deg/s (above the catalogue's fastest reference, 3000 "
      "deg/s; a spinning projectile's gyro may need more); |dtheta| >= pi in one sample is always "
      "rejected (aliasing)")
      ->type_name("W")
      ->check(number_above(0, "must be positive"))
      ->group(group);
  add_number(app, "--max-accel", max_accel,
             "reject samples whose |dvel|/dt exceeds A m/s^2 (2000: about 200 g)")
      ->type_name("A")
      ->check(number_above(0, "must be positive"))
      ->group(group);
}

io::ImuReadOptions ImuOptions::read_options() const {
  io::ImuReadOptions read;
  read.t0 = 0.0;
  read.max_gap = max_gap;
  read.plausible = true;
  read.max_rate_rad_s = max_rate_dps * std::numbers::pi / 180.0;
  read.max_accel_mps2 = max_accel;
  read.first_is_history = history();
  return read;
}

void InitOptions::add(CLI::App& app, const std::string& init_role, const std::string& file_role) {
  const std::string group = "initial state";
  add_text(app, "--init", init,
           "initial state \"t,lat,lon,h,vN,vE,vD,roll,pitch,yaw\" [s, deg, deg, m, m/s, deg]" + init_role)
      ->type_name("STATE")
      ->group(group);
  add_text(
      app, "--init-file", init_file,
      file_role +
          ": text (10 columns), .npy or kf-gins (11 columns), told apart by the extension and the column "
          "count")
      ->type_name("FILE")
      ->group(group);
  add_read_format(
      app, "--init-format", init_format,
      "read --init-file as F: auto, text, npy or kf-gins (a file that is not F is an error naming its "
      "line)")
      ->group(group);
}

void InitOptions::add_max_height(CLI::App& app) {
  add_number(app, "--max-height", bounds.max_h, "initial heights up to H m (the floor is -12000 m)")
      ->type_name("H")
      ->check(number_above(bounds.min_h, "must be above -12000"))
      ->group("initial state");
}

void InitOptions::check() const {
  if (init.has_value() == init_file.has_value())
    throw io::InputError("give exactly one of --init, --init-file");
  if (init && read_format())
    throw io::InputError("--init-format: only with --init-file");
}

std::optional<io::FileFormat> InitOptions::read_format() const {
  return io::parse_read_format(init_format, "--init-format");
}

void NavFormatOption::add(CLI::App& app, const std::string& help) {
  add_text(app, "--format", format, help)
      ->type_name("F")
      ->check(io_check("--format",
                       [](const std::string& f, const std::string& what) { io::parse_file_format(f, what); }))
      ->group("output");
}

io::FileFormat NavFormatOption::resolve(const std::optional<std::string>& path, const std::string& what,
                                        bool npy_ok) const {
  const io::FileFormat f = format ? io::parse_file_format(*format, "--format")
                           : path ? io::format_of(*path)
                                  : io::FileFormat::text;
  if (f == io::FileFormat::npy && !npy_ok)
    throw io::InputError("--format npy: " + what + " is text (text or kf-gins)");
  if (path)
    io::check_format_path(f, *path, what);
  else if (f == io::FileFormat::npy)
    throw io::InputError("--format npy: binary, not for standard output (give --out FILE.npy)");
  return f;
}

void GravityOption::add(CLI::App& app) {
  std::string known;
  for (const auto& m : wgs84::kGravityModels)
    known += (known.empty() ? "" : ", ") + std::string(m.name);
  app.add_option("--gravity", name,
                 "normal-gravity model of the run, for the kernels and the reference generator alike: wgs84 "
                 "(NIMA TR8350.2 eq. 4-1 x 4-3), grs80-series (Moritz 1980 cut after sin^4), kf-gins "
                 "(KF-GINS earth.h: "
                 "Moritz to sin^8, its height terms), somigliana-free-air "
                 "(Somigliana x (1 - 2h/a), as pyins)")
      ->type_name("NAME")
      ->check(CLI::Validator(
          [known](std::string& text) -> std::string {
            return wgs84::find_gravity_model(text) ? std::string()
                                                   : "unknown model '" + text + "' (known: " + known + ")";
          },
          ""))
      ->capture_default_str()
      ->group("gravity");
}

void GravityOption::apply() const {
  wgs84::set_gravity_model(*wgs84::find_gravity_model(name));
}

namespace {
/// A repeatable option: one value per occurrence, every occurrence kept.
CLI::Option* add_repeatable(CLI::App& app, const std::string& name, std::vector<std::string>& values,
                            const std::string& help, const std::string& type) {
  return app.add_option(name, values, help)
      ->type_name(type)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->group("Your own kernels");
}
}  // namespace

void PluginOption::add(CLI::App& app, bool with_programs) {
  add_repeatable(app, "--plugin", files,
                 "a kernel plugin (a shared library built with strapbench_add_kernel_plugin): its kernels "
                 "run beside the catalogue's; repeatable. It runs inside this process and can crash it",
                 "FILE.so");
  if (!with_programs)
    return;
  add_repeatable(app, "--program", programs,
                 "an external program as a kernel, NAME=COMMAND (one argument: quote it), run once per "
                 "reference without a shell; COMMAND's placeholders {imu} {init} {out} {rate} {case} are "
                 "replaced by the IMU file it reads, the initial state, the navigation file it writes (one "
                 "line per update), the IMU rate and the case's name; repeatable",
                 "NAME=COMMAND");
  add_repeatable(app, "--program-samples", program_samples,
                 "the IMU samples per navigation update of a --program (1 to 1024; 1 when not given): it "
                 "writes one line per N samples; repeatable",
                 "NAME=N");
  app.add_option("--program-timeout", program_timeout,
                 "seconds a --program may take per run before it is killed (its run a finding)")
      ->type_name("SECONDS")
      ->capture_default_str()
      ->group("Your own kernels");
}

void GpsStartOption::add(CLI::App& app, const std::string& default_help) {
  add_text(
      app, "--gps-start", text,
      "the GPS week and seconds of week of t = 0, for kf-gins navigation files (11 columns: week, seconds "
      "of week, lat, lon, h, vN, vE, vD, roll, pitch, yaw; t = (week - W) x 604800 + sow - S). Default: " +
          default_help)
      ->type_name("W,S")
      ->check(io_check("--gps-start",
                       [](const std::string& t, const std::string& what) { io::parse_gps_time(t, what); }))
      ->group("GPS time");
}

io::GpsTime GpsStartOption::time() const {
  return text ? io::parse_gps_time(*text, "--gps-start") : io::GpsTime{};
}

io::GpsClock GpsStartOption::clock() const {
  return text ? io::GpsClock(time()) : io::GpsClock();
}

}  // namespace strapbench::cli
