#pragma once
// What the physics-neutral pipeline (problem/pipeline.hpp) asks of a PDE: its integrands, the
// class of its matrix, the number of field components and its energy norm. Each PDE is one
// WeakForm; the pipeline does the rest (assembly, constraints, dependencies, solve, condition,
// post) the same way for all of them.
#include <memory>
#include <string>
#include <vector>

#include "assembly/boundary_conditions.hpp"
#include "core/errors.hpp"
#include "physics/diffusion_terms.hpp"
#include "post/error_norms.hpp"
#include "solvers/matrix_class.hpp"

namespace pum {

template <class Scalar>
using Terms = std::vector<std::unique_ptr<const Integrand<Scalar>>>;

template <class Scalar>
class WeakForm {
 public:
  virtual ~WeakForm() = default;
  /// e.g. "poisson", "reaction_diffusion(c=(0,1))".
  virtual std::string name() const = 0;
  /// Field components C (1 or 2): the system has C·dofs unknowns (assembly/integrand.hpp).
  virtual int components() const = 0;
  /// The assembled matrix's class with this essential method (the solver and condition policy).
  virtual MatrixClass matrix_class(EssentialMethod method) const = 0;
  /// Domain terms that use gradients: with stabilised nodal integration their gradients are the
  /// smoothed ones. `source`: f per component.
  virtual Terms<Scalar> gradient_terms() const = 0;
  /// Domain terms of values only (reaction, source): integrated on the cell rule, or with SCNI on
  /// the smoothing cells' interior rules.
  virtual Terms<Scalar> value_terms(const ComponentData<Scalar>& source) const = 0;
  /// ∫ h·v ds on a Neumann part (h per component).
  virtual Terms<Scalar> neumann_terms(const ComponentData<Scalar>& flux) const = 0;
  /// A Robin-type part ∂u/∂n − α·u = g (the form knows α; Helmholtz: α = i·k): −α∫u v ds on the
  /// left, ∫ g v ds on the right. Forms without one throw InputError("boundary", ...); io rejects
  /// the boundary kind before that, with the entry's path.
  virtual Terms<Scalar> impedance_terms(const ComponentData<Scalar>& /*g*/) const {
    throw InputError("boundary", "an impedance boundary needs pde.kind \"helmholtz\"; " + name() + " has none");
  }
  /// The flux t(u) the Nitsche terms pair with the trace (diffusion ∂u/∂n, elasticity σ(u)·n), for
  /// the components with a datum in `g` (physics/diffusion_terms.hpp, BoundaryFlux).
  virtual BoundaryFlux nitsche_flux(const ComponentData<Scalar>& g) const = 0;
  /// The material's scale of a fixed dimensionless β and of the penalty (elasticity: 2(λ + μ)).
  virtual double essential_scale() const { return 1.0; }
  /// Weak imposition of u = g on a Dirichlet part by Nitsche with the form's own flux.
  Terms<Scalar> nitsche_terms(const ApproximationSpace& space, const ComponentData<Scalar>& g,
                              const NitscheParameter& parameter) const {
    Terms<Scalar> t;
    t.push_back(std::make_unique<NitscheIntegrand<Scalar>>(space, g, parameter, nitsche_flux(g), essential_scale()));
    return t;
  }
  /// … or by a penalty (α).
  virtual Terms<Scalar> penalty_terms(const ApproximationSpace& space, const ComponentData<Scalar>& g,
                                      double alpha) const = 0;
  /// The energy norm's weights (post/error_norms.hpp).
  virtual EnergyWeights energy_weights() const = 0;
};

}  // namespace pum
