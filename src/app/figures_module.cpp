#include "app/figures_module.hpp"

#include "app/runtime_module.hpp"

namespace ranav {

const FigureWriter& figure_writer() {
  static const FigureWriter& module = runtime_module_interface<FigureWriter>("ranav_figures", kFiguresModuleEntry, kFiguresModuleVersion);
  return module;
}

}  // namespace ranav
