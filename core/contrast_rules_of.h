#ifndef RIDGELINE_CORE_CONTRAST_RULES_OF_H_
#define RIDGELINE_CORE_CONTRAST_RULES_OF_H_

#include "core/detect_options.h"
#include "core/edge_contrast.h"

namespace ridgeline {

// The edge-contrast rules that `rules` turn on, with the switches each
// depends on (a band rule runs only with ended lines, and so on).
ContrastRules ContrastRulesOf(const DetectOptions::Rules& rules);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CONTRAST_RULES_OF_H_
