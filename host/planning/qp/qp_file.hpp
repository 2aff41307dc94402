#pragma once
// The QP file format (docs/qp.md): one problem per JSON file with keys n, m, H (row-major n×n), g,
// A (row-major m×n), lbA, ubA, lb, ub; an infinite bound is null or |v| ≥ 1e20. A sequence of
// problems is a folder of files named in solve order: qp-000001.json, qp-000002.json, ...
#include <optional>
#include <string>
#include <vector>

#include "planning/qp/qp_problem.hpp"

namespace hri::qp {

// Largest sizes a QP file may declare (docs/qp.md); checked, with every array's length, before
// anything is allocated. The MPC's problems have n = 70 and m < 1000.
inline constexpr int kMaxQpFileVariables = 2000;
inline constexpr int kMaxQpFileConstraints = 20000;

struct QpFileResult {
  std::optional<QpProblem> problem;
  std::string error;  // "<file>: key 'H': expected 9 numbers, got 8" and the like
};

QpFileResult readQpFile(const std::string& path);
QpFileResult parseQpJson(const std::string& text, const std::string& source_name);
// Writes with full double precision; infinite bounds as null. Returns an error message or "".
std::string writeQpFile(const std::string& path, const QpProblem& p);
// The files of a problem folder in solve order (qp-*.json, sorted), or {path} for a file.
// error is set when the path does not exist or a folder holds no qp-*.json file.
std::vector<std::string> listQpFiles(const std::string& path, std::string& error);
std::string qpFileName(int index);  // "qp-000001.json" for index 1

}  // namespace hri::qp
