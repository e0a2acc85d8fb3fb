#include "validate/report/html_scene_json.h"

#include "common/base/error.h"

namespace ocular::validate {

using Json = nlohmann::json;

namespace {

Json figure_to_json(const HtmlFigure& f) {
  return {{"caption", f.caption}, {"data_uri", f.data_uri},
          {"bar", {{"kind", int(f.bar.kind)}, {"lo", f.bar.lo}, {"hi", f.bar.hi}, {"unit", f.bar.unit}}}};
}

HtmlFigure figure_from_json(const Json& j) {
  HtmlFigure f;
  f.caption = j.at("caption").get<std::string>();
  f.data_uri = j.at("data_uri").get<std::string>();
  const int kind = j.at("bar").at("kind").get<int>();
  if (kind < ColorBar::None || kind > ColorBar::Diverging) throw InputError("html scene: bad color bar kind");
  f.bar.kind = ColorBar::Kind(kind);
  f.bar.lo = j["bar"].at("lo").get<double>();
  f.bar.hi = j["bar"].at("hi").get<double>();
  f.bar.unit = j["bar"].at("unit").get<std::string>();
  return f;
}

Json figures_to_json(const std::vector<HtmlFigure>& v) {
  Json a = Json::array();
  for (const HtmlFigure& f : v) a.push_back(figure_to_json(f));
  return a;
}

std::vector<HtmlFigure> figures_from_json(const Json& a) {
  std::vector<HtmlFigure> v;
  for (const Json& f : a) v.push_back(figure_from_json(f));
  return v;
}

}  // namespace

Json html_scene_to_json(const HtmlScene& scene) {
  Json methods = Json::array();
  for (const HtmlMethod& m : scene.methods)
    methods.push_back({{"images", figures_to_json(m.images)},
                       {"heat_maps", figures_to_json(m.heat_maps)},
                       {"ao_error", {{"lo", m.ao_error.lo}, {"hi", m.ao_error.hi}, {"counts", m.ao_error.counts},
                                     {"below", m.ao_error.below}, {"above", m.ao_error.above}}}});
  return {{"reference", figures_to_json(scene.reference)}, {"methods", methods}};
}

HtmlScene html_scene_from_json(const Json& j) {
  try {
    HtmlScene s;
    s.reference = figures_from_json(j.at("reference"));
    for (const Json& m : j.at("methods")) {
      HtmlMethod hm;
      hm.images = figures_from_json(m.at("images"));
      hm.heat_maps = figures_from_json(m.at("heat_maps"));
      const Json& h = m.at("ao_error");
      hm.ao_error.lo = h.at("lo").get<double>();
      hm.ao_error.hi = h.at("hi").get<double>();
      hm.ao_error.counts = h.at("counts").get<std::vector<size_t>>();
      hm.ao_error.below = h.at("below").get<size_t>();
      hm.ao_error.above = h.at("above").get<size_t>();
      s.methods.push_back(std::move(hm));
    }
    return s;
  } catch (const Json::exception& e) {
    throw InputError(std::string("html scene: ") + e.what());
  }
}

}  // namespace ocular::validate
