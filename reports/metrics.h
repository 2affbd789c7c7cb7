#pragma once
// Metrics: the named figures one part of the reproduction measured (numbers in SI or the unit
// its name ends with, e.g. pitch_rms_deg), and a few texts (an observer list, a fall reason).
// Written by each part as DIR/metrics.json (a flat JSON object, numbers with 17 significant
// digits so that they read back exactly) and read back by the report.
#include <map>
#include <string>

namespace braver {

class Metrics {
 public:
  void Set(const std::string& key, double value) { numbers_[key] = value; }
  void SetText(const std::string& key, const std::string& value) { texts_[key] = value; }
  bool Has(const std::string& key) const { return numbers_.count(key) > 0; }
  // InputError naming the key and the file it came from when it is missing.
  double Get(const std::string& key) const;
  double GetOr(const std::string& key, double fallback) const;
  std::string Text(const std::string& key) const;  // "" when missing
  const std::map<std::string, double>& numbers() const { return numbers_; }

  void WriteJson(const std::string& path) const;  // InputError if it cannot be written
  // InputError naming the path if it is missing or not a flat JSON object.
  static Metrics ReadJson(const std::string& path);

 private:
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> texts_;
  std::string source_ = "(in memory)";
};

}  // namespace braver
