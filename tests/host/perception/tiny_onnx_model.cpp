#include "tiny_onnx_model.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <vector>

namespace hri::perception::test {

namespace {

// Minimal protobuf writer: varints, length-delimited fields and nested messages.
class Proto {
 public:
  Proto& varint(int field, std::uint64_t value) {
    key(field, 0);
    raw(value);
    return *this;
  }
  Proto& bytes(int field, const std::string& value) {
    key(field, 2);
    raw(value.size());
    out_ += value;
    return *this;
  }
  Proto& message(int field, const Proto& m) { return bytes(field, m.out_); }
  const std::string& str() const { return out_; }

 private:
  void key(int field, int wire) { raw((static_cast<std::uint64_t>(field) << 3) | wire); }
  void raw(std::uint64_t v) {
    while (v >= 0x80) {
      out_.push_back(static_cast<char>((v & 0x7f) | 0x80));
      v >>= 7;
    }
    out_.push_back(static_cast<char>(v));
  }
  std::string out_;
};

// ONNX field numbers (onnx.proto, IR version 7).
Proto tensor(const std::string& name, std::initializer_list<std::int64_t> dims,
             const std::vector<float>& values) {
  Proto t;
  for (std::int64_t d : dims) t.varint(1, static_cast<std::uint64_t>(d));  // dims
  t.varint(2, 1);                                                          // FLOAT
  t.bytes(8, name);
  std::string raw(values.size() * sizeof(float), '\0');
  std::memcpy(raw.data(), values.data(), raw.size());  // little-endian hosts
  t.bytes(9, raw);                                     // raw_data
  return t;
}

Proto intsAttribute(const std::string& name, std::initializer_list<std::int64_t> values) {
  Proto a;
  a.bytes(1, name);
  for (std::int64_t v : values) a.varint(8, static_cast<std::uint64_t>(v));  // ints
  a.varint(20, 7);                                                           // INTS
  return a;
}

Proto node(const std::string& op, std::initializer_list<std::string> inputs,
           const std::string& output, std::initializer_list<Proto> attributes = {}) {
  Proto n;
  for (const std::string& i : inputs) n.bytes(1, i);
  n.bytes(2, output);
  n.bytes(3, output + "_node");
  n.bytes(4, op);
  for (const Proto& a : attributes) n.message(5, a);
  return n;
}

Proto valueInfo(const std::string& name, std::initializer_list<std::int64_t> dims) {
  Proto shape;
  for (std::int64_t d : dims) shape.message(1, Proto().varint(1, static_cast<std::uint64_t>(d)));
  Proto tensor_type;
  tensor_type.varint(1, 1).message(2, shape);  // elem_type FLOAT, shape
  Proto type;
  type.message(1, tensor_type);
  Proto v;
  v.bytes(1, name).message(2, type);
  return v;
}

}  // namespace

bool writeTinyHeatmapOnnx(const std::string& path, int height, int width) {
  // Input is BGR in [0, 1] (blobFromImage with scale 1/255, no channel swap).
  const std::vector<float> weights = {
      -1.0f, 1.5f,  -1.0f,  // channel 0: green
      -1.0f, -1.0f, 1.5f,   // channel 1: red
  };
  const std::vector<float> bias = {0.0f, 0.0f};
  Proto graph;
  graph.message(
      1, node("Conv", {"image", "w", "b"}, "score", {intsAttribute("kernel_shape", {1, 1})}));
  graph.message(1, node("Relu", {"score"}, "relu"));
  graph.message(1, node("MaxPool", {"relu"}, "heatmaps",
                        {intsAttribute("kernel_shape", {2, 2}), intsAttribute("strides", {2, 2})}));
  graph.bytes(2, "tiny_heatmaps");
  graph.message(5, tensor("w", {2, 3, 1, 1}, weights));
  graph.message(5, tensor("b", {2}, bias));
  graph.message(11, valueInfo("image", {1, 3, height, width}));
  graph.message(12, valueInfo("heatmaps", {1, 2, height / 2, width / 2}));
  Proto opset;
  opset.bytes(1, "").varint(2, 11);
  Proto model;
  model.varint(1, 7).bytes(2, "hri-motion test").message(7, graph).message(8, opset);
  std::ofstream out(path, std::ios::binary);
  out << model.str();
  return static_cast<bool>(out);
}

}  // namespace hri::perception::test
