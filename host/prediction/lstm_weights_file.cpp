#include "prediction/lstm_weights_file.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace hri::prediction::lstm {

namespace {

constexpr int kMaxUncertaintySteps = 1000;  // per-step radii of a forecast: 10 here

// Name, shape and storage of every tensor the file must hold.
struct TensorSlot {
  std::string name;
  int rows;
  int cols;
  double* data;  // column-major storage (Eigen default)
  bool seen = false;
};

template <int In>
void addCell(const std::string& prefix, CellWeights<In>& c, std::vector<TensorSlot>* slots) {
  slots->push_back({prefix + ".wx", kGates, In, c.wx.data()});
  slots->push_back({prefix + ".wh", kGates, kHidden, c.wh.data()});
  slots->push_back({prefix + ".b", kGates, 1, c.b.data()});
}

std::vector<TensorSlot> slotsOf(NetworkWeights& w) {
  std::vector<TensorSlot> s;
  addCell("enc0", w.enc0, &s);
  addCell("enc1", w.enc1, &s);
  addCell("dec0", w.dec0, &s);
  addCell("dec1", w.dec1, &s);
  s.push_back({"out.w", kInput, kHidden, w.out_w.data()});
  s.push_back({"out.b", kInput, 1, w.out_b.data()});
  return s;
}

std::string dimsString() {
  std::ostringstream s;
  s << "input=" << kInput << " hidden=" << kHidden << " layers=" << kLayers << " window=" << kWindow
    << " steps=" << kSteps << " grid_s=" << kGridS;
  return s.str();
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

LoadResult loadModelFile(const std::string& path, ModelFile* out) {
  LoadResult r;
  std::ifstream in(path);
  if (!in) {
    r.error = "cannot open LSTM weights file '" + path + "'";
    return r;
  }
  auto fail = [&](int line, const std::string& what) {
    r.ok = false;
    r.error = path + ":" + std::to_string(line) + ": " + what;
    return r;
  };
  ModelFile model;
  std::vector<TensorSlot> slots = slotsOf(model.weights);
  std::string line;
  int lineno = 0;
  if (!std::getline(in, line)) return fail(1, "empty file (expected 'hri-lstm-predictor 1')");
  ++lineno;
  {
    std::istringstream hs(line);
    std::string magic;
    int version = 0;
    if (!(hs >> magic >> version) || magic != "hri-lstm-predictor") {
      return fail(1, "not an hri LSTM weights file (expected 'hri-lstm-predictor 1')");
    }
    if (version != kWeightsFormatVersion) {
      return fail(1, "format version " + std::to_string(version) + " is not supported (expected " +
                         std::to_string(kWeightsFormatVersion) + ")");
    }
  }
  bool ended = false, have_scale = false, have_baseline = false;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ls(line);
    std::string kind;
    if (!(ls >> kind) || kind[0] == '#') continue;
    if (kind == "end") {
      ended = true;
      break;
    }
    if (kind == "meta") {
      std::string key, value;
      ls >> key;
      std::getline(ls >> std::ws, value);
      if (key.empty()) return fail(lineno, "meta line without a key");
      if (key == "dims" && value != dimsString()) {
        return fail(lineno, "network dimensions '" + value + "' do not match this build's '" +
                                dimsString() + "'");
      }
      model.meta[key] = value;
      continue;
    }
    if (kind != "tensor") return fail(lineno, "unknown record '" + kind + "'");
    std::string name;
    int rows = 0, cols = 0;
    if (!(ls >> name >> rows >> cols) || rows <= 0 || cols <= 0) {
      return fail(lineno, "malformed tensor header (expected 'tensor <name> <rows> <cols>')");
    }
    // Check the shape against what this build expects before reading any values.
    const std::string shape = std::to_string(rows) + "x" + std::to_string(cols);
    TensorSlot* slot = nullptr;
    for (TensorSlot& s : slots) {
      if (s.name == name) slot = &s;
    }
    if (name == "norm.scale" || name == "out.baseline") {
      if (rows != 1 || cols != 1) {
        return fail(lineno, "tensor '" + name + "' has shape " + shape + ", expected 1x1");
      }
      if (name == "out.baseline" && have_baseline) {
        return fail(lineno, "tensor 'out.baseline' appears twice");
      }
    } else if (name.rfind("uncertainty.", 0) == 0) {
      // N checked before allocating (fuzz_lstm_weights: "1 2000000000" allocated 16 GB).
      if (rows != 1 || cols > kMaxUncertaintySteps) {
        return fail(lineno, "tensor '" + name + "' has shape " + shape +
                                ", expected 1xN, N <= " + std::to_string(kMaxUncertaintySteps));
      }
    } else if (slot == nullptr) {
      return fail(lineno, "unknown tensor '" + name + "'");
    } else if (slot->rows != rows || slot->cols != cols) {
      return fail(lineno, "tensor '" + name + "' has shape " + shape + ", expected " +
                              std::to_string(slot->rows) + "x" + std::to_string(slot->cols));
    } else if (slot->seen) {
      return fail(lineno, "tensor '" + name + "' appears twice");
    }
    std::vector<double> values(static_cast<size_t>(rows) * cols);
    for (int i = 0; i < rows; ++i) {
      if (!std::getline(in, line)) {
        return fail(lineno, "tensor '" + name + "' ends after " + std::to_string(i) + " of " +
                                std::to_string(rows) + " rows");
      }
      ++lineno;
      std::istringstream vs(line);
      for (int j = 0; j < cols; ++j) {
        double v;
        if (!(vs >> v)) {
          return fail(lineno, "tensor '" + name + "' row " + std::to_string(i) +
                                  " has fewer than " + std::to_string(cols) + " numbers");
        }
        if (!std::isfinite(v)) {
          return fail(lineno, "tensor '" + name + "' holds a non-finite value");
        }
        values[static_cast<size_t>(i) * cols + j] = v;
      }
      std::string extra;
      if (vs >> extra) {
        return fail(lineno, "tensor '" + name + "' row " + std::to_string(i) + " has more than " +
                                std::to_string(cols) + " numbers");
      }
    }
    if (name == "norm.scale") {
      if (!(values[0] > 0.0)) return fail(lineno, "tensor 'norm.scale' must be positive");
      model.scale_m = values[0];
      have_scale = true;
    } else if (name == "out.baseline") {
      model.weights.baseline_gain = values[0];
      have_baseline = true;
    } else if (slot == nullptr) {
      model.uncertainty_p95[name.substr(12)] = values;
    } else {
      for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j)
          slot->data[j * rows + i] = values[static_cast<size_t>(i) * cols + j];
      slot->seen = true;
    }
  }
  if (!ended) return fail(lineno, "missing 'end' (file truncated?)");
  for (const TensorSlot& s : slots) {
    if (!s.seen) return fail(lineno, "tensor '" + s.name + "' is missing");
  }
  if (!have_scale) return fail(lineno, "tensor 'norm.scale' is missing");
  *out = std::move(model);
  r.ok = true;
  return r;
}

bool saveModelFile(const std::string& path, const ModelFile& model, std::string* error) {
  std::ofstream o(path);
  if (!o) {
    if (error) *error = "cannot write '" + path + "'";
    return false;
  }
  o << "hri-lstm-predictor " << kWeightsFormatVersion << "\n";
  o << "# encoder-decoder LSTM hand predictor; see docs/prediction.md for the format\n";
  o << "meta dims " << dimsString() << "\n";
  for (const auto& [k, v] : model.meta) {
    if (k != "dims") o << "meta " << k << " " << v << "\n";
  }
  auto write = [&](const std::string& name, int rows, int cols, const double* colmajor) {
    o << "tensor " << name << " " << rows << " " << cols << "\n";
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) o << (j ? " " : "") << fmt(colmajor[j * rows + i]);
      o << "\n";
    }
  };
  write("norm.scale", 1, 1, &model.scale_m);
  NetworkWeights copy = model.weights;
  for (const TensorSlot& s : slotsOf(copy)) write(s.name, s.rows, s.cols, s.data);
  // Optional (absent in older files = 0: plain network output).
  if (model.weights.baseline_gain != 0.0) write("out.baseline", 1, 1, &copy.baseline_gain);
  for (const auto& [name, v] : model.uncertainty_p95) {
    if (v.empty()) continue;
    write("uncertainty." + name, 1, static_cast<int>(v.size()), v.data());
  }
  o << "end\n";
  o.flush();
  if (!o) {
    if (error) *error = "write to '" + path + "' failed";
    return false;
  }
  return true;
}

}  // namespace hri::prediction::lstm
