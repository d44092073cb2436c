#include "pcsd/pipeline/collaborative.hpp"

namespace pcsd {
namespace {

const char* const kPhaseKeys[2] = {"phase1", "phase2"};
const char* const kDefaultShrinkage[2] = {"hard_threshold", "wiener"};

/// Calls f(key, field) for every section both phases share (shrinkage is per phase).
template <class F>
void for_each_shared(PhaseStages& s, F&& f) {
  f("sampling", s.sampling);
  f("patch", s.patch);
  f("similarity", s.similarity);
  f("support", s.support);
  f("boundary", s.boundary);
  f("estimate", s.estimate);
  f("laplacian", s.laplacian);
  f("aggregation", s.aggregation);
}

template <class T>
std::string default_type(const T& field) {
  if constexpr (std::is_same_v<T, StageSpec<SeedSampler>> || std::is_same_v<T, StageSpec<Aggregation>> ||
                std::is_same_v<T, StageSpec<SupportEstimator>>)
    return field.type;
  else if constexpr (std::is_same_v<T, PatchSettings> || std::is_same_v<T, BoundarySettings> ||
                     std::is_same_v<T, EstimateSettings>)
    return {};
  else return field.stage.type;
}

std::string type_of(const YAML::Node& n, const std::string& fallback) {
  if (n.IsScalar()) return n.Scalar();
  if (n.IsMap() && n["type"] && n["type"].IsScalar()) return n["type"].Scalar();
  return fallback;
}

/// A phase's section: the shared one overlaid key by key with the phase's, unless the phase picks
/// another implementation, whose parameters the shared section's would not fit.
YAML::Node merge(const YAML::Node& shared, const YAML::Node& over, const std::string& stage_default) {
  if (!shared.IsDefined() || shared.IsNull() || !over.IsMap() || !shared.IsMap()) return over;
  if (!stage_default.empty() && type_of(over, "") != "" && type_of(over, "") != type_of(shared, stage_default))
    return over;
  YAML::Node merged = YAML::Clone(shared);
  for (const auto& kv : over) merged[kv.first.Scalar()] = kv.second;
  return merged;
}

/// The pilot's defaults: the robust MLS on a ladder of three radii (LPA-ICI; docs/results.md, "An
/// adaptive-radius pilot"). A pilot section of the same type is read over them key by key, as a phase's
/// section is over the shared one (`scales: 1` turns the ladder off); one of another type replaces them.
YAML::Node pilot_section(const YAML::Node& given) {
  YAML::Node defaults(YAML::NodeType::Map);
  defaults["type"] = "mls";
  defaults["scales"] = 3;
  if (!given.IsDefined() || given.IsNull() || (given.IsScalar() && given.Scalar() == "mls")) return defaults;
  return merge(defaults, given, "mls");
}

/// Reads one field from `node`, reporting errors under `path`.`key`.
template <class T>
void read_field(const config::Section& where, const char* key, const YAML::Node& node, T& field) {
  YAML::Node holder(YAML::NodeType::Map);
  if (node.IsDefined()) holder[key] = node;
  const config::Section parent{holder, where.path, where.source};
  config::Codec<T>::read(parent, key, node, field);
}

}  // namespace

CollaborativeParams CollaborativeParams::parse(const config::Section& section, const std::vector<const char*>& extra) {
  CollaborativeParams p;
  config::Reader r(section);
  for (const char* key : extra) r.accept(key);
  r.accept(kPhaseKeys[0]);
  r.accept(kPhaseKeys[1]);
  r("pipeline", p.pipeline, "pipeline settings");
  r.accept("pilot");
  read_field(section, "pilot", pilot_section(section.child("pilot").node), p.pilot);
  for_each_shared(p.shared_, [&](const char* key, auto& field) { r(key, field, "shared stage section"); });
  r.finish();

  for (int k = 0; k < 2; ++k) {
    const config::Section over = section.child(kPhaseKeys[k]);
    config::Reader keys(over);
    for_each_shared(p.shared_, [&](const char* key, auto&) { keys.accept(key); });
    keys.accept("shrinkage");
    keys.finish();
    PhaseStages& phase = p.phases[static_cast<std::size_t>(k)];
    phase = p.shared_;
    phase.shrinkage = StageSpec<Shrinkage>(kDefaultShrinkage[k]);
    for_each_shared(phase, [&](const char* key, auto& field) {
      const config::Section own = over.child(key);
      if (!own.node.IsDefined()) return;
      read_field(over, key, merge(section.child(key).node, own.node, default_type(field)), field);
      p.overridden_[static_cast<std::size_t>(k)].insert(key);
    });
    read_field(over, "shrinkage", over.child("shrinkage").node, phase.shrinkage);
    const PatchSettings& patch = phase.patch;
    if (patch.max_points > 0 && patch.max_points < patch.min_points) {
      const bool own = p.overridden_[static_cast<std::size_t>(k)].count("patch") > 0;
      (own ? over : section).child("patch").fail(
          "max_points", std::to_string(patch.max_points) + " is below min_points (" +
                            std::to_string(patch.min_points) + "); 0 for no cap");
    }
  }
  return p;
}

YAML::Node CollaborativeParams::to_yaml() const {
  YAML::Node n(YAML::NodeType::Map);
  n["pipeline"] = config::to_yaml(pipeline);
  n["pilot"] = config::Codec<StageSpec<Denoiser>>::write(pilot);
  PhaseStages shared = shared_;
  for_each_shared(shared, [&](const char* key, auto& field) {
    n[key] = config::Codec<std::decay_t<decltype(field)>>::write(field);
  });
  for (int k = 0; k < 2; ++k) {
    YAML::Node phase(YAML::NodeType::Map);
    PhaseStages effective = phases[static_cast<std::size_t>(k)];
    phase["shrinkage"] = config::Codec<StageSpec<Shrinkage>>::write(effective.shrinkage);
    for_each_shared(effective, [&](const char* key, auto& field) {
      if (overridden_[static_cast<std::size_t>(k)].count(key))
        phase[key] = config::Codec<std::decay_t<decltype(field)>>::write(field);
    });
    n[kPhaseKeys[k]] = phase;
  }
  return n;
}

}  // namespace pcsd
