#pragma once

// The checks every bench row records, one-shot or lifelong: the validator's verdict and, with
// --simulate, Box2D's contacts (and the run's result, for the execution columns). A row type has
// verdict, conflicts, errors, simTime, robotContacts, wallContacts and message; a failing check is
// a message, never an exception.

#include <chrono>
#include <exception>
#include <optional>
#include <string>

#include "bench_csv.hpp"
#include "wfsim/plan.hpp"
#include "wfsim/scenario.hpp"
#include "wfsim/sim/simulator.hpp"
#include "wfsim/validator.hpp"

namespace wfsim::bench {

template <class RowType>
void validateInto(RowType& row, const Scenario& scenario, const Plan& plan) {
  try {
    const ValidationReport report = validatePlan(scenario, plan);
    row.verdict = report.valid() ? "valid" : "invalid";
    row.conflicts = static_cast<long long>(report.conflicts.size());
    row.errors = static_cast<long long>(report.errors.size());
    if (!report.errors.empty()) row.message = joinMessages(row.message, report.errors.front());
  } catch (const std::exception& e) {
    row.verdict = "invalid";
    row.message = joinMessages(row.message, std::string("validate: ") + e.what());
  }
}

// Returns the run's result for the caller's further columns; nothing when it failed.
template <class RowType>
std::optional<sim::SimResult> simulateInto(RowType& row, const Scenario& scenario, const Plan& plan,
                                           const sim::SimOptions& options = sim::SimOptions{}) {
  const auto start = std::chrono::steady_clock::now();
  try {
    sim::SimResult result = sim::simulate(scenario, plan, options);
    row.simTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    row.robotContacts = result.robotContacts;
    row.wallContacts = result.wallContacts;
    return result;
  } catch (const std::exception& e) {
    row.message = joinMessages(row.message, std::string("simulate: ") + e.what());
    return std::nullopt;
  }
}

}  // namespace wfsim::bench
