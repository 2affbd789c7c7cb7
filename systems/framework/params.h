#pragma once
// Params: the parameters of one block in a text spec (a YAML map), read by the block's factory
// with typed getters. Every error names the block, the line of the spec and the parameter, and
// says what was expected. After the factory ran, CheckAllUsed() rejects unknown keys (typos).
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <set>
#include <string>
#include <vector>

namespace braver {

class Params {
 public:
  // `where` is e.g. "filter_demo.yaml:12, block 'lpf' (LowPassFilter)".
  Params(YAML::Node node, std::string where, std::set<std::string> reserved = {});

  bool Has(const std::string& key) const;
  double GetDouble(const std::string& key) const;
  double GetDouble(const std::string& key, double fallback) const;
  int GetInt(const std::string& key) const;
  int GetInt(const std::string& key, int fallback) const;
  bool GetBool(const std::string& key, bool fallback) const;
  std::string GetString(const std::string& key) const;
  std::string GetString(const std::string& key, const std::string& fallback) const;
  // A number or a list of numbers; a single number is broadcast to `size` entries.
  Eigen::VectorXd GetVector(const std::string& key, int size) const;
  Eigen::VectorXd GetVector(const std::string& key, int size, double fallback) const;
  // The raw YAML of a structured parameter (a list or map), or a null node.
  YAML::Node GetNode(const std::string& key) const { return Find(key); }
  // An InputError naming this block and `key`.
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;
  const std::string& where() const { return where_; }

  // Throws InputError listing the keys no getter asked for, with the ones that were asked for.
  void CheckAllUsed() const;

 private:
  YAML::Node Find(const std::string& key) const;

  YAML::Node node_;
  std::string where_;
  std::set<std::string> reserved_;
  mutable std::set<std::string> used_;
};

}  // namespace braver
