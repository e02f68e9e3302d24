"""Analysis ``mesh-surrogate``: the fitted equivalent stiffness model of Section 7.2.1 (Eq. 7.1).

One chunk per sampled relative twist computes the exact contact states on the (δ̄ × phase) grid;
the assembly fits the Legendre × Fourier coefficients and validates the fast mesh against the
contact model at random off-grid states.
"""

from math import degrees, radians

import numpy as np

from gearvib.analyses.base import Analysis, InputRuleError, JSONDict, Progress
from gearvib.analyses.rules.gear_pair import check_mesh_design
from gearvib.analysis_catalogue import SUMMARIES
from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.schemas.mesh_surrogate_analysis import (
    MeshSurrogateOptions,
    MeshSurrogateResult,
    SurrogateBasisResult,
    SurrogateQuantity,
    SurrogateSettings,
    SurrogateValidation,
)
from gearvib.solver.mesh.force import PairMesh
from gearvib.solver.mesh.surrogate import (
    FITTED,
    SurrogateRanges,
    fit_samples,
    merge_samples,
    surrogate_grid,
    surrogate_samples,
)
from gearvib.solver.mesh.surrogate_force import SurrogateMesh, validate_surrogate


def surrogate_ranges(settings: SurrogateSettings) -> SurrogateRanges:
    """The solver's fitted ranges (SI) and grid of the options' ``settings`` (µm, degrees)."""
    return SurrogateRanges(
        deflection_range_m=(settings.deflection_min_um * 1e-6, settings.deflection_max_um * 1e-6),
        twist_range_rad=(radians(settings.twist_min_deg), radians(settings.twist_max_deg)),
        deflection_points=settings.deflection_points,
        twist_points=settings.twist_points,
        positions=settings.positions,
        deflection_degree=settings.deflection_degree,
        twist_degree=settings.twist_degree,
        harmonics=settings.harmonics,
    )


def check_surrogate(design: GearPairDesign, options: MeshSurrogateOptions) -> None:
    """The mesh rules of the design, and a fitted twist range within the meshing limits."""
    check_mesh_design(design)
    if abs(options.twist_min_deg) > 0.5 or abs(options.twist_max_deg) > 0.5:
        raise InputRuleError(
            ("options", "twist_max_deg"),
            "relative twists beyond ±0.5° separate whole contact lines",
        )


def _mesh(design: GearPairDesign, options: MeshSurrogateOptions) -> PairMesh:
    return PairMesh.from_design(design, options.segments_per_line, options.network)


def plan_surrogate(design: GearPairDesign, options: MeshSurrogateOptions) -> list[JSONDict]:
    """One chunk per sampled relative twist."""
    return [
        {"index": i, "twist_rad": float(t)}
        for i, t in enumerate(surrogate_grid(surrogate_ranges(options)).twists_rad)
    ]


def run_surrogate_chunk(
    design: GearPairDesign, options: MeshSurrogateOptions, chunk: JSONDict, progress: Progress
) -> JSONDict:
    """Exact equivalent quantities at one twist on the deflection × phase grid."""
    grid = surrogate_grid(surrogate_ranges(options))
    progress(0.0, f"twist {degrees(chunk['twist_rad']):.4f}°")
    samples = surrogate_samples(
        _mesh(design, options), grid.deflections_m, float(chunk["twist_rad"]), grid.phases
    )
    progress(1.0, "done")
    return {"index": chunk["index"], **{name: values.tolist() for name, values in samples.items()}}


def assemble_surrogate(
    design: GearPairDesign, options: MeshSurrogateOptions, results: list[JSONDict]
) -> MeshSurrogateResult:
    """Fit, then validate the fast mesh at random off-grid states."""
    grid = surrogate_grid(surrogate_ranges(options))
    parts = [
        {k: np.asarray(v) for k, v in r.items() if k != "index"}
        for r in sorted(results, key=lambda r: r["index"])
    ]
    fit = fit_samples(merge_samples(parts), grid)
    mesh = _mesh(design, options)
    check = validate_surrogate(mesh, SurrogateMesh.from_mesh(fit, mesh), options.validation_states)
    basis = fit.basis
    return MeshSurrogateResult(
        basis=SurrogateBasisResult(
            deflection_degree=basis.deflection_degree,
            twist_degree=basis.twist_degree,
            harmonics=basis.harmonics,
            deflection_range_um=[v * 1e6 for v in basis.deflection_range_m],
            twist_range_deg=[degrees(v) for v in basis.twist_range_rad],
            terms="c[a][d][f]: a Legendre degree in x_δ, d in x_γ; F_0 = 1, "
            "F_{2h−1} = cos(2πh·phase), F_{2h} = sin(2πh·phase), phase in mesh "
            "periods; P_n Legendre polynomials",
        ),
        quantities=[
            SurrogateQuantity(
                name=name,
                coefficients=fit.coefficients[name].tolist(),
                rms_value=fit.rms_value[name],
                fit_rms_relative_error=fit.rms_error[name],
                fit_max_relative_error=fit.max_error[name],
                validation_rms_relative_error=check.rms_error[name],
                validation_max_relative_error=check.max_error[name],
            )
            for name in FITTED
        ],
        samples=fit.samples,
        validation=SurrogateValidation(
            states=check.states,
            contact_states=check.contact_states,
            force_rms_relative_error=check.force_rms_error,
            force_max_relative_error=check.force_max_error,
            twist_moment_rms_relative_error=check.twist_moment_rms_error,
            twist_moment_max_relative_error=check.twist_moment_max_error,
        ),
    )


ANALYSES = [
    Analysis(
        name="mesh-surrogate",
        summary=SUMMARIES["mesh-surrogate"],
        design_type=GearPairDesign,
        options_model=MeshSurrogateOptions,
        result_model=MeshSurrogateResult,
        plan=plan_surrogate,
        run_chunk=run_surrogate_chunk,
        assemble=assemble_surrogate,
        check=check_surrogate,
    ),
]
