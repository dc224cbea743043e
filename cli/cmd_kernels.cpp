// strapbench kernels: the catalogue and the loaded plugins' kernels, one line per kernel.
#include <cstdio>
#include <string>

#include "commands.hpp"
#include "options.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/plugin.hpp"

namespace strapbench::cli {

int cmd_kernels(int argc, char** argv, int first) {
  auto app =
      make_app("strapbench kernels [--names] [--plugin FILE.so]",
               "Output: per kernel its name, samples per update N, coning and sculling orders (the power of "
               "the update\ninterval in the per-update error on the coning / sculling references), its "
               "description, and its source.\n");
  bool names_only = false;
  app->add_flag(
      "--names", names_only,
      "the kernel names only, one per line (for scripts: `for k in $(strapbench kernels --names)`)");
  PluginOption plugins;
  plugins.add(*app, false);
  if (!parse(*app, argc, argv, first))
    return print_help(*app);
  validate::load_plugins(plugins.files);
  if (!names_only)
    std::printf(
        "max|phi|: rotation per update [rad] up to which the algorithms hold to their declared orders "
        "(kernels/README.md, Validity); `mechanize` warns past it\n"
        "pole[m]: distance from the pole axis within which a kernel that keeps NED is not run (`mechanize` "
        "stops it); 'safe': no tan(lat) or 1/cos(lat) anywhere\n");
  if (!names_only)
    std::printf("%-24s %2s %6s %8s %7s %7s  %s\n", "name", "N", "coning", "sculling", "max|phi|", "pole[m]",
                "description / source");
  for (const validate::KernelEntry& e : validate::kernel_table()) {
    const KernelInfo& k = *e.info;
    const std::string name(k.name);
    if (names_only) {
      std::printf("%s\n", name.c_str());
      continue;
    }
    const std::string pole = k.pole_distance_m > 0 ? std::to_string(int(k.pole_distance_m)) : "safe";
    const std::string from = e.kind == validate::KernelKind::catalogue
                                 ? std::string()
                                 : std::string(validate::kind_name(e.kind)) + " " + e.origin + "; ";
    std::printf("%-24s %2d %6d %8d %7.2f %7s  %.*s\n%63s%s%.*s\n", name.c_str(), k.samples, k.coning_order,
                k.sculling_order, k.max_phi, pole.c_str(), int(k.description.size()), k.description.data(),
                "source: ", from.c_str(), int(k.source.size()), k.source.data());
  }
  return 0;
}

}  // namespace strapbench::cli
