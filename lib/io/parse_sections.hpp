#pragma once
// The sections of a problem file, each parsed and echoed side by side in parse_<section>.cpp
// (internal to io; parse_problem() and to_json() in problem_parser.cpp call them in order).
// Every parse_* throws InputError with the JSON path; every *_json writes only the keys that
// apply to the chosen kind, so that parsing the echo reproduces the section.
#include <vector>

#include <nlohmann/json.hpp>

#include "geometry/domain.hpp"
#include "problem/problem_spec.hpp"

namespace pum::parse {

using nlohmann::json;

DomainSpec parse_domain(const json& value);
json domain_json(const DomainSpec& spec);

NodesSpec parse_nodes(const json& value);
json nodes_json(const NodesSpec& spec);

PuSpec parse_pu(const json& value);
json pu_json(const PuSpec& spec);

EnrichmentSectionSpec parse_enrichment(const json& value, const Domain& domain);
json enrichment_json(const EnrichmentSectionSpec& spec);

PdeSpec parse_pde(const json& value);
json pde_json(const PdeSpec& spec);

AnalyticFieldParams parse_exact(const json& value, const Domain& domain);
json exact_json(const AnalyticFieldParams& field);

std::vector<BoundarySpec> parse_boundary(const json& value, const Domain& domain);
json boundary_json(const std::vector<BoundarySpec>& boundary);

EssentialOptions parse_essential(const json& value, PuKind pu, int order, const EnrichmentSectionSpec& enrichment);
json essential_json(const EssentialOptions& spec);

IntegrationOptions parse_integration(const json& value, const PuSpec& pu, const NodesSpec& nodes, const Domain& domain,
                                     const EnrichmentSectionSpec& enrichment, const AnalyticFieldParams& exact);
json integration_json(const IntegrationOptions& spec);

SolverOptions parse_solver(const json& value);
json solver_json(const SolverOptions& spec);

OutputSpec parse_output(const json& value);
json output_json(const OutputSpec& spec);

}  // namespace pum::parse
