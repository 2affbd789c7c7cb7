#include "apps/cli.h"

#include <algorithm>
#include <iostream>
#include <map>

namespace braver {

int Parse(CLI::App& app, const std::vector<std::string>& args) {
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them reversed
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << "braver " << app.get_name() << ": " << e.what() << "\n\n" << app.help();
    return 2;
  }
  return -1;
}

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  for (size_t a = 0; a <= text.size();) {
    const size_t b = std::min(text.find(',', a), text.size());
    if (b > a) out.push_back(text.substr(a, b - a));
    a = b + 1;
  }
  return out;
}

CLI::Option* AddEngineOption(CLI::App& app, PlantEngine* engine) {
  const std::map<std::string, PlantEngine> engines = {{"simbody", PlantEngine::kSimbody}, {"mujoco", PlantEngine::kMujoco}};
  return app
      .add_option("--engine", *engine,
                  "physics engine of the plant: simbody (Hunt-Crossley contact) | mujoco (MuJoCo's soft contact)")
      ->transform(CLI::CheckedTransformer(engines, CLI::ignore_case))
      ->default_str(PlantEngineName(*engine));
}

}  // namespace braver
