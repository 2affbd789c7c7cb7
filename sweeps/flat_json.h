#pragma once
// ReadFlatJson: the fields of a JSON object file (a run's summary.json) as (name, text) pairs in
// file order, nested objects flattened to "a.b" and lists to "a_0", "a_1", ...; null is "".
// An absent or malformed file gives no fields (a run that crashed before writing it).
#include <string>
#include <utility>
#include <vector>

namespace braver {

std::vector<std::pair<std::string, std::string>> ReadFlatJson(const std::string& path);

}  // namespace braver
