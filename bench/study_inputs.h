#pragma once
// What both render studies (sbn-render-study, sbn-temporal-study) read the same way: the
// scene and the environment maps named by --scene and --env, and the CSV they append rows to.
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cli/args.h"
#include "render/gltf.h"
#include "render/image.h"

namespace sbn::bench {

// "dir/name.ext" -> "name": the scene's and the maps' names in the rows.
inline std::string base_name(const std::string& path) {
  auto slash = path.rfind('/');
  std::string b = slash == std::string::npos ? path : path.substr(slash + 1);
  auto dot = b.rfind('.');
  return dot == std::string::npos ? b : b.substr(0, dot);
}

struct StudyInputs {
  std::string scene_name;
  render::Scene scene;
  std::vector<std::pair<std::string, render::Image>> envs;  // (name, map)
};

inline StudyInputs load_study_inputs(const Args& args) {
  StudyInputs in;
  const std::string scene_path = args.get("scene", "");
  in.scene_name = base_name(scene_path);
  in.scene = render::load_gltf(scene_path);
  for (const std::string& e : split_list(args.get("env", ""))) in.envs.emplace_back(base_name(e), render::read_exr(e));
  if (in.envs.empty()) throw UsageError("--env names no file");
  return in;
}

// Opens `path` for appending rows, writing `header` first if the file is new.
inline std::ofstream open_rows(const std::string& path, const char* header) {
  const bool fresh = !std::ifstream(path).good();
  std::ofstream out(path, std::ios::app);
  if (!out) throw std::runtime_error("cannot write " + path);
  if (fresh) out << header << "\n";
  return out;
}

}  // namespace sbn::bench
