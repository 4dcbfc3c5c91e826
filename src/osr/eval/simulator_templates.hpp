#pragma once
// The simulator's eigenspace templates as a model (`osr eval detect`'s default): the chapter's
// 432 (osr sim templates --chapter-432), in any of the lighting and background variants.

#include <string>
#include <vector>

#include "osr/vision/eigen_model.hpp"

namespace osr::eval {

// Which of the simulator's templates a model is trained on.
struct SimulatorTemplates {
  bool sunny_too = false;                // the 432 lit overcast and also lit by the sun …
  std::vector<double> sun_azimuths_deg;  // … once per sun azimuth (empty: the scene's own sun)
  bool keep_ground = false;              // the floor and the cast shadow as background, not 0
};

// The osr commands that make those templates, for a person.
std::string describe(const SimulatorTemplates& set);

// The simulator's 432 chapter templates (grayscale) trained at width×height with K; the
// templates' object boxes come from the renderer's labels. Throws InvalidOptions when they do
// not train (K larger than the templates).
vision::EigenModel simulator_template_model(int width, int height, int k,
                                            const SimulatorTemplates& set = {});

// 0.5, not 0.500000: numbers as a person writes them in the descriptions.
std::string short_number(double x);

}  // namespace osr::eval
