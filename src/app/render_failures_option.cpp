#include "app/render_failures_option.hpp"

#include <filesystem>
#include <iostream>

#include "app/figures_module.hpp"

namespace ranav {

void add_render_failures_option(CLI::App* cmd, RenderFailuresOption& opt) {
  opt.option = cmd->add_option("--render-failures", opt.dir,
                               "After the run, a top-down PNG of every trial that did not succeed, in DIR "
                               "(default OUT/failures)")
                   ->expected(0, 1);
}

int render_failures_if_asked(const RenderFailuresOption& opt, const std::string& out_dir) {
  if (!opt.option || opt.option->count() == 0) return 0;
  const std::string dir = opt.dir.empty() ? (std::filesystem::path(out_dir) / "failures").string() : opt.dir;
  try {
    const FailureRenders r = figure_writer().render_failures(out_dir, dir);
    std::cout << r.files.size() << " failed trials rendered into " << dir << "/ (" << static_cast<long>(r.ms)
              << " ms)\n";
    for (const auto& k : r.skipped) std::cout << "  " << k << " crashed: not re-simulated\n";
  } catch (const DeterminismError& e) {
    std::cerr << "ranav: --render-failures: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace ranav
