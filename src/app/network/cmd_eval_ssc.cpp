// `ranav eval-ssc --model A.pt [--model B.pt]... --data DIR [--out DIR]`: the
// semantic scene completion table of the paper's Section III on a held-out
// dataset: the raw scan (when the data stores the scan's classes) and each
// model, with the SemanticKITTI completion IoU, precision, recall, per-class
// IoU and mIoU, and the inference speed on one core (thread CPU time of the
// forward passes; decoding the data is not timed). Writes DIR/ssc.csv and
// DIR/ssc.md (beside the paper's LMSCNet row) atomically.
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "app/cli.hpp"
#include "app/module_commands.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"
#include "completion/data/raw_baseline.hpp"
#include "completion/data/ssc_dataset.hpp"
#include "completion/ssc_model.hpp"
#include "metrics/ssc_metrics.hpp"
#include "common/thread_cpu_clock.hpp"

namespace ranav {
namespace {

struct SscRow {
  std::string method, model;
  SscConfusion confusion;
  double cpu_s = 0.0;  // inference CPU seconds over all frames
  size_t frames = 0;
  int64_t params = 0, macs = 0;
};

std::string pct(double v) {
  if (std::isnan(v)) return "nan";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", 100.0 * v);
  return b;
}

std::string num(double v, const char* fmt) {
  if (!std::isfinite(v)) return "nan";
  char b[32];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

double fps(const SscRow& r) { return r.cpu_s > 0.0 ? static_cast<double>(r.frames) / r.cpu_s : NAN; }
double ms_per_frame(const SscRow& r) { return r.frames ? 1e3 * r.cpu_s / static_cast<double>(r.frames) : NAN; }

std::string csv(const std::vector<SscRow>& rows) {
  std::ostringstream o;
  o << "method,model,frames,iou,precision,recall,miou";
  for (int c = 1; c < SscConfusion::K; ++c) o << ",iou_" << ssc::class_name(static_cast<uint8_t>(c));
  o << ",fps,ms_per_frame,params,gmac\n";
  for (const auto& r : rows) {
    const SscConfusion& m = r.confusion;
    o << r.method << "," << r.model << "," << r.frames << "," << pct(m.completion_iou()) << ","
      << pct(m.completion_precision()) << "," << pct(m.completion_recall()) << "," << pct(m.miou());
    for (int c = 1; c < SscConfusion::K; ++c) o << "," << pct(m.class_iou(c));
    o << "," << num(fps(r), "%.1f") << "," << num(ms_per_frame(r), "%.3f") << "," << r.params << ","
      << num(1e-9 * static_cast<double>(r.macs), "%.4f") << "\n";
  }
  return o.str();
}

std::string markdown(const std::vector<SscRow>& rows, const std::string& data, size_t frames) {
  std::ostringstream o;
  o << "# Semantic scene completion (paper Section III)\n\n"
    << "Held-out data: `" << data << "` (" << frames << " frames, synthetic urban scenes and a simulated 3-D LiDAR). "
    << "Metrics are SemanticKITTI's (completion IoU / precision / recall over occupied vs empty, mIoU over the "
       "classes without empty), in %. FPS is on one CPU core (thread CPU time of the forward passes). The paper's "
       "row is LMSCNet on SemanticKITTI test on an RTX 4090: other data, other hardware.\n\n"
    << "| method | IoU | precision | recall | mIoU |";
  for (int c = 1; c < SscConfusion::K; ++c) o << " " << ssc::class_name(static_cast<uint8_t>(c)) << " |";
  o << " FPS (1 core) | params | GMAC |\n|---|---|---|---|---|";
  for (int c = 1; c < SscConfusion::K; ++c) o << "---|";
  o << "---|---|---|\n";
  for (const auto& r : rows) {
    const SscConfusion& m = r.confusion;
    o << "| " << r.method << " | " << pct(m.completion_iou()) << " | " << pct(m.completion_precision()) << " | "
      << pct(m.completion_recall()) << " | " << pct(m.miou()) << " |";
    for (int c = 1; c < SscConfusion::K; ++c) o << " " << pct(m.class_iou(c)) << " |";
    o << " " << num(fps(r), "%.1f") << " | " << (r.params ? std::to_string(r.params) : "-") << " | "
      << (r.macs ? num(1e-9 * static_cast<double>(r.macs), "%.3f") : "-") << " |\n";
  }
  o << "| LMSCNet (paper, SemanticKITTI, RTX 4090) | 55.32 | 77.11 | - | 17.01 |";
  for (int c = 1; c < SscConfusion::K; ++c) o << " - |";
  o << " 13.5 (GPU) | - | - |\n";
  return o.str();
}

}  // namespace

void register_eval_ssc(CLI::App& app, int& exit_code) {
  struct Args {
    std::vector<std::string> models;
    std::string data, out = "results/ssc";
    int batch = 1;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("eval-ssc", module_command("eval-ssc").description);
  cmd->add_option("--model", args->models, "Model file written by `ranav train` (repeatable)");
  cmd->add_option("--data", args->data, "Held-out dataset folder written by `ranav dataset`")->required();
  cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
  cmd->add_option("--batch", args->batch, "Frames per forward pass (the closed loop runs one)")->check(CLI::Range(1, 1024))->capture_default_str();
  cmd->callback([args, &exit_code] {
    const ssc::SscDataset data = ssc::SscDataset::open(args->data);
    std::vector<completion::SscModel> models;
    for (const auto& path : args->models) {
      models.push_back(completion::SscModel::load(path));
      const completion::SscModel& m = models.back();
      if (m.grid() != data.spec())
        throw InputError(path + ": trained on a " + std::to_string(m.grid().nx) + "x" + std::to_string(m.grid().ny) +
                         "x" + std::to_string(m.grid().nz) + " grid, " + args->data + " has " +
                         std::to_string(data.spec().nx) + "x" + std::to_string(data.spec().ny) + "x" +
                         std::to_string(data.spec().nz) + " (or another voxel size)");
      if (m.input_channels() == 2 && !data.has_free())
        throw InputError(path + ": needs the free-space channel, which " + args->data + " does not store");
    }
    std::vector<ssc::SscFrame> frames;
    frames.reserve(data.size());
    for (size_t i = 0; i < data.size(); ++i) frames.push_back(data.load(i));
    if (frames.empty()) throw InputError(args->data + ": no frames");
    std::vector<const ssc::SscFrame*> ptrs;
    for (const auto& f : frames) ptrs.push_back(&f);

    std::vector<SscRow> rows;
    if (data.has_hit_class()) {
      SscRow r{"raw", "-", {}, 0.0, frames.size(), 0, 0};
      for (const auto& f : frames) {
        const double t0 = thread_cpu_seconds();
        const std::vector<uint8_t> p = ssc::raw_prediction(f);
        r.cpu_s += thread_cpu_seconds() - t0;
        r.confusion.add(p, f.label);
      }
      rows.push_back(std::move(r));
    }
    // One core: the speed column is per core, and one thread is deterministic.
    completion::set_torch_threads(1);
    for (size_t k = 0; k < models.size(); ++k) {
      const completion::SscModel& m = models[k];
      SscRow r{m.method(), args->models[k], {}, 0.0, frames.size(), m.parameter_count(), m.macs_per_frame()};
      m.complete({ptrs.begin(), ptrs.begin() + std::min<size_t>(ptrs.size(), 2)}, args->batch);  // warm-up
      for (size_t start = 0; start < ptrs.size(); start += static_cast<size_t>(args->batch)) {
        const std::vector<const ssc::SscFrame*> chunk(
            ptrs.begin() + static_cast<std::ptrdiff_t>(start),
            ptrs.begin() + static_cast<std::ptrdiff_t>(std::min(ptrs.size(), start + args->batch)));
        const double t0 = thread_cpu_seconds();
        const std::vector<std::vector<uint8_t>> pred = m.complete(chunk, args->batch);
        r.cpu_s += thread_cpu_seconds() - t0;
        for (size_t i = 0; i < chunk.size(); ++i) r.confusion.add(pred[i], chunk[i]->label);
      }
      rows.push_back(std::move(r));
    }

    ensure_directory(args->out);
    write_file_atomic(args->out + "/ssc.csv", csv(rows));
    write_file_atomic(args->out + "/ssc.md", markdown(rows, args->data, frames.size()));
    std::printf("%-14s %7s %9s %7s %7s", "method", "IoU", "precision", "recall", "mIoU");
    for (int c = 1; c < SscConfusion::K; ++c) std::printf(" %8s", ssc::class_name(static_cast<uint8_t>(c)));
    std::printf(" %8s %9s\n", "fps", "ms/frame");
    for (const auto& r : rows) {
      const SscConfusion& m = r.confusion;
      std::printf("%-14s %7s %9s %7s %7s", r.method.c_str(), pct(m.completion_iou()).c_str(),
                  pct(m.completion_precision()).c_str(), pct(m.completion_recall()).c_str(), pct(m.miou()).c_str());
      for (int c = 1; c < SscConfusion::K; ++c) std::printf(" %8s", pct(m.class_iou(c)).c_str());
      std::printf(" %8s %9s\n", num(fps(r), "%.1f").c_str(), num(ms_per_frame(r), "%.2f").c_str());
    }
    std::printf("%-14s %7s %9s %7s %7s   (paper: LMSCNet, SemanticKITTI test, 13.5 FPS on an RTX 4090)\n",
                "paper-lmscnet", "55.32", "77.11", "-", "17.01");
    std::printf("wrote %s/ssc.csv and %s/ssc.md (%zu frames of %s)\n", args->out.c_str(), args->out.c_str(),
                frames.size(), args->data.c_str());
    exit_code = 0;
  });
}

}  // namespace ranav
