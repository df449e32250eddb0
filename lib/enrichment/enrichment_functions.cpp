#include "enrichment/enrichment_functions.hpp"

#include <algorithm>
#include <cstdio>

namespace pum {

namespace {

std::string number_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.15g", value);
  return buffer;
}

}  // namespace

EnrichmentError::EnrichmentError(std::string parameter, double value, std::string expected, int entry)
    : InputError(std::move(parameter), "expected " + expected + ", got " + number_text(value)),
      value(value),
      expected(std::move(expected)),
      entry(entry),
      detail_("expected " + this->expected + ", got " + number_text(value)) {}

IntegrationNeeds combine(const std::vector<IntegrationNeeds>& needs) {
  IntegrationNeeds out;
  int smooth = 0, singular = 0;
  for (const IntegrationNeeds& n : needs) {
    int& largest = n.singular ? singular : smooth;
    largest = std::max(largest, n.degree_increase);
    out.singular = out.singular || n.singular;
    out.wave_number = std::max(out.wave_number, n.wave_number);
    for (const Vec2& p : n.singular_points)
      if (std::find(out.singular_points.begin(), out.singular_points.end(), p) == out.singular_points.end())
        out.singular_points.push_back(p);
  }
  out.degree_increase = smooth + singular;
  return out;
}

int lowest_added_degree(const BasisContext& context) {
  const int lowest = context.form == ApproximationForm::pum ? 0 : std::max(context.pu_order, 0) + 1;
  return context.has_constant ? std::max(lowest, 1) : lowest;
}

}  // namespace pum
