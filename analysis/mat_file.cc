#include "analysis/mat_file.h"

#include <matio.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace elevsim {

namespace {

bool is_keyword(const std::string& s) {
  static const char* const kw[] = {"break",      "case",   "catch",    "classdef", "continue", "else",      "elseif",
                                   "end",        "for",    "function", "global",   "if",       "otherwise", "parfor",
                                   "persistent", "return", "spmd",     "switch",   "try",      "while"};
  return std::find(std::begin(kw), std::end(kw), s) != std::end(kw);
}

// the fields of a CSV line; a field in double quotes may hold commas, and ""
// inside it is one quote (RFC 4180)
std::vector<std::string> split_line(const std::string& line) {
  std::vector<std::string> v(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"')
      v.back() += '"', ++i;
    else if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      v.emplace_back();
    else
      v.back() += c;
  }
  return v;
}

bool parse_number(const std::string& s, double& x) {
  if (s.empty()) {
    x = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  return ec == std::errc() && p == s.data() + s.size();
}

struct VarFree {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using Var = std::unique_ptr<matvar_t, VarFree>;

matvar_t* char_var(const std::string& s) {
  size_t dims[2] = {1, s.size()};
  return Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, dims, const_cast<char*>(s.data()), 0);
}

matvar_t* column_var(const MatColumn& c) {
  if (c.is_text()) {
    size_t dims[2] = {c.text.size(), 1};
    matvar_t* cell = Mat_VarCreate(nullptr, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0);
    for (size_t i = 0; i < c.text.size(); ++i) Mat_VarSetCell(cell, static_cast<int>(i), char_var(c.text[i]));
    return cell;
  }
  size_t dims[2] = {c.values.size(), 1};
  return Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(c.values.data()), 0);
}

std::string char_text(const matvar_t* v) {
  if (!v || v->class_type != MAT_C_CHAR || v->rank != 2) return {};
  const size_t n = v->dims[0] * v->dims[1];
  if (v->data_type == MAT_T_UINT16 || v->data_type == MAT_T_UTF16) {  // read back as 16-bit characters
    const auto* c = static_cast<const uint16_t*>(v->data);
    std::string s;
    for (size_t i = 0; i < n; ++i) s += static_cast<char>(c[i]);
    return s;
  }
  return std::string(static_cast<const char*>(v->data), n);
}

}  // namespace

std::string matlab_field_name(const std::string& column) {
  std::string s;
  for (char ch : column) s += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) s = "x" + s;
  if (s.size() > 63) s.resize(63);
  if (is_keyword(s)) s += "_";
  return s;
}

MatTable mat_table(const std::string& name, const Table& t,
                   const std::function<std::string(const std::string&)>& unit_of) {
  MatTable m{name, {}};
  for (size_t j = 0; j < t.names.size(); ++j)
    m.columns.push_back({matlab_field_name(t.names[j]), unit_of(t.names[j]), t.columns[j], {}});
  return m;
}

MatTable mat_table_from_csv(const std::string& name, const std::string& csv,
                            const std::function<std::string(const std::string&)>& unit_of) {
  std::stringstream in(csv);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("mat_table_from_csv: no header");
  const std::vector<std::string> header = split_line(line);
  std::vector<std::vector<std::string>> fields(header.size());
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> row = split_line(line);
    if (row.size() != header.size()) throw std::runtime_error("mat_table_from_csv: a row's field count differs");
    for (size_t j = 0; j < row.size(); ++j) fields[j].push_back(row[j]);
  }
  MatTable m{name, {}};
  for (size_t j = 0; j < header.size(); ++j) {
    MatColumn c{matlab_field_name(header[j]), unit_of(header[j]), {}, {}};
    std::vector<double> v(fields[j].size());
    bool numeric = true;
    for (size_t i = 0; i < v.size() && numeric; ++i) numeric = parse_number(fields[j][i], v[i]);
    if (numeric)
      c.values = std::move(v);
    else
      c.text = fields[j];
    m.columns.push_back(std::move(c));
  }
  return m;
}

void write_mat(const std::filesystem::path& file, const std::vector<MatTable>& tables) {
  mat_t* mat = Mat_CreateVer(file.c_str(), nullptr, MAT_FT_MAT5);
  if (!mat) throw std::runtime_error("cannot create the MAT-file " + file.string());
  bool ok = true;
  for (const MatTable& t : tables) {
    std::vector<const char*> names;
    for (const auto& c : t.columns) names.push_back(c.name.c_str());
    names.push_back("units");
    size_t one[2] = {1, 1};
    Var units(Mat_VarCreateStruct(nullptr, 2, one, names.data(), static_cast<unsigned>(names.size() - 1)));
    Var var(Mat_VarCreateStruct(t.name.c_str(), 2, one, names.data(), static_cast<unsigned>(names.size())));
    if (!units || !var) {
      ok = false;
      break;
    }
    for (const auto& c : t.columns) {
      Mat_VarSetStructFieldByName(var.get(), c.name.c_str(), 0, column_var(c));
      Mat_VarSetStructFieldByName(units.get(), c.name.c_str(), 0, char_var(c.unit));
    }
    Mat_VarSetStructFieldByName(var.get(), "units", 0, units.release());
    // uncompressed: zlib saves little on noisy doubles (14 % on a run), and
    // matio 1.5.23 reads a compressed struct of strings back with holes
    if (Mat_VarWrite(mat, var.get(), MAT_COMPRESSION_NONE) != 0) {
      ok = false;
      break;
    }
  }
  if (Mat_Close(mat) != 0) ok = false;
  if (!ok) throw std::runtime_error("cannot write the MAT-file " + file.string());
}

MatTable read_mat(const std::filesystem::path& file, const std::string& name) {
  mat_t* mat = Mat_Open(file.c_str(), MAT_ACC_RDONLY);
  if (!mat) throw std::runtime_error("cannot open the MAT-file " + file.string());
  Var var(Mat_VarRead(mat, name.c_str()));
  Mat_Close(mat);
  if (!var || var->class_type != MAT_C_STRUCT)
    throw std::runtime_error(file.string() + ": no struct variable '" + name + "'");
  MatTable t{name, {}};
  const unsigned n = Mat_VarGetNumberOfFields(var.get());
  char* const* names = Mat_VarGetStructFieldnames(var.get());
  matvar_t* units = Mat_VarGetStructFieldByName(var.get(), "units", 0);
  for (unsigned k = 0; k < n; ++k) {
    const std::string field = names[k];
    if (field == "units") continue;
    matvar_t* f = Mat_VarGetStructFieldByName(var.get(), field.c_str(), 0);
    MatColumn c{field, char_text(units ? Mat_VarGetStructFieldByName(units, field.c_str(), 0) : nullptr), {}, {}};
    if (f->class_type == MAT_C_DOUBLE && f->data_type == MAT_T_DOUBLE) {
      const auto* d = static_cast<const double*>(f->data);
      c.values.assign(d, d + f->dims[0] * f->dims[1]);
    } else if (f->class_type == MAT_C_CELL) {
      const size_t rows = f->dims[0] * f->dims[1];
      for (size_t i = 0; i < rows; ++i) c.text.push_back(char_text(Mat_VarGetCell(f, static_cast<int>(i))));
    } else {
      throw std::runtime_error(file.string() + ": field '" + field + "' of '" + name + "' is neither double nor cell");
    }
    t.columns.push_back(std::move(c));
  }
  return t;
}

}  // namespace elevsim
