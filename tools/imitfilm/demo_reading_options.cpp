#include "tools/imitfilm/demo_reading_options.hpp"

namespace imitfilm::tools {

bool read_demo_motion(cli::Args& args, imitation::DemoMotion& motion, std::string& error) {
  const char* text = args.value("demo-motion");
  if (text == nullptr || imitation::parse_demo_motion(text, motion)) return true;
  error = std::string("--demo-motion wants labels or estimated, got '") + text + "'";
  return false;
}

bool apply_demo_reading_options(cli::Args& args, std::string& error) {
  if (!imitation::choose_models(args.value(kModelsOption.name), error)) return false;
  double cut_penalty = imitation::segmentation_in_use().cut_penalty;
  double least_p = imitation::segmentation_in_use().min_probability;
  if (!args.get_double(kCutPenaltyOption.name, cut_penalty) || !args.get_double(kLeastPOption.name, least_p)) {
    error = args.error();
    return false;
  }
  return imitation::choose_segmentation(cut_penalty, least_p, error);
}

}  // namespace imitfilm::tools
