"""``casadock retract``: reel the latched probe in at constant rate, by the optimal profile, or
under a receding-horizon controller (mpc) on perturbed plants."""

from __future__ import annotations

import math

from .. import interrupt, progress
from ..errors import NumericalError
from ..ocp import HESSIANS, ControlProblem, SolverOptions
from ..params import ParameterError
from ..report.histories import write_family_history, write_retraction_history, write_spatial_retraction_history
from ..drive import Bounds, Manoeuvre
from ..progress import Progress
from ..studies import STARTS, STRATEGIES, TOLERANCE, RetractionStudySummary, retract
from ..studies.latched import check_uniform
from ..ocp.ekf import UNRESOLVED_DECAY
from ..params.sensors import sensors_from
from ..studies.mpc import ESTIMATORS, HORIZON, ITERATIONS, Estimation, study_mpc
from ..studies.spatial_retraction import retract_spatial
from ..report.histories import FORMATS
from ..report.provenance import provenance, write_metadata
from .common import (add_scenario_options, check_workers, emit_json, naming_flags, output_dir, path_arg,
                     scenario_and_sources, section_values)



def register(ap) -> None:
    ap.add_argument("--model", choices=("planar", "spatial"), default="planar",
                    help="planar (the paper's), or spatial: the latched start of the spatial docking, a probe "
                    "that bends in two planes and twists, E_vib by family (--strategy constant, or optimal with up "
                    "to 5 links) [%(default)s]")
    ap.add_argument("--strategy", default="optimal", metavar="{constant,optimal,mpc}",
                    help="constant rate with smooth ramps, the IPOPT-optimal profile, or a receding-horizon "
                    "controller (rate and torque) flown on --plants perturbed plants [%(default)s]")
    ap.add_argument("--from", dest="initial", type=float, default=10.0, metavar="M",
                    help="deployed length at the start [m] [%(default)s]")
    ap.add_argument("--to", dest="final", type=float, default=5.0, metavar="M",
                    help="deployed length at the end [m] [%(default)s]")
    ap.add_argument("--duration", type=float, default=60.0, metavar="S", help="duration [s] [%(default)s]")
    ap.add_argument("--start", default="latched", metavar="{latched,mode}",
                    help="latched: the state the long-probe docking simulation ends in; mode: a pure first "
                    "elastic mode [%(default)s]")
    ap.add_argument("--mode-energy", type=float, default=1.0, metavar="J",
                    help="vibration energy of the --start mode state [J] [%(default)s]")
    ap.add_argument("--intervals", type=int, default=200, metavar="N", help="control intervals [%(default)s]")
    ap.add_argument("--max-rate", type=float, default=Bounds.rate, metavar="M/S", help="|dl/dt| bound [%(default)s]")
    ap.add_argument("--max-acceleration", type=float, default=Bounds.acceleration, metavar="M/S2",
                    help="|d2l/dt2| bound [%(default)s]")
    ap.add_argument("--max-jerk", type=float, default=Bounds.jerk, metavar="M/S3",
                    help="|d3l/dt3| bound [%(default)s]")
    ap.add_argument("--extension", action="store_true", help="allow the optimal profile to extend the probe too")
    ap.add_argument("--torque", type=float, default=None, metavar="N_M",
                    help="also optimise the tug's attitude torque, bounded by this [N m] (e.g. 50)")
    ap.add_argument("--torque-rate", type=float, default=Bounds.torque_rate, metavar="N_M/S",
                    help="the torque's slew-rate bound [N m/s] [%(default)s]")
    ap.add_argument("--samples", type=int, default=10, metavar="K",
                    help="output points per control interval, where the peaks are sampled [%(default)s]")
    ap.add_argument("--tolerance", type=float, default=TOLERANCE, metavar="TOL",
                    help="CVODES' relative and absolute tolerance of the simulations [%(default)s]")
    ap.add_argument("--ensemble", type=int, default=0, metavar="K",
                    help="also simulate the profiles from K starts near the start state, to report E_vib(T)'s "
                    "mean and spread: from the latched start the motion is chaotic (docs/retraction.md) [off]")
    ap.add_argument("--spread", type=float, default=1e-9, metavar="EPS",
                    help="relative perturbation of the ensemble's start speeds [%(default)s]")
    ap.add_argument("--workers", type=int, default=1, metavar="W",
                    help="processes for the ensemble's or the plants' simulations [%(default)s]")
    ap.add_argument("--plants", type=int, default=20, metavar="K",
                    help="mpc: plants drawn (EJ +-10 %%, debris inertia +-20 %%, their own docking) [%(default)s]")
    ap.add_argument("--seed", type=int, default=0, metavar="S", help="mpc: the plants' seed [%(default)s]")
    ap.add_argument("--replan-every", type=float, default=3.0, metavar="S",
                    help="mpc: seconds between re-plans, a whole number of intervals [%(default)s]")
    ap.add_argument("--horizon", type=float, default=HORIZON, metavar="S",
                    help="mpc: each re-plan's window [s], a whole number of intervals; 0: to the end of the "
                    "manoeuvre [%(default)s]")
    ap.add_argument("--delay", type=float, default=None, metavar="S",
                    help="mpc: from a measurement to the moment its plan takes over [s], a whole number of "
                    "intervals within --replan-every; the previous plan is flown meanwhile [one interval]")
    ap.add_argument("--replan-iterations", type=int, default=ITERATIONS, metavar="K",
                    help="mpc: IPOPT iterations per re-plan: a fixed budget, so that no host's speed or load "
                    "changes the result [%(default)s]")
    ap.add_argument("--estimator", default="none", metavar="{none,ekf}",
                    help="mpc: what the controller knows of the plant's state: its own (none), or an extended "
                    "Kalman filter's estimate from the star tracker, gyro, reel encoder and root strain gauges "
                    "([sensors] of --scenario, --set sensors.KEY=VALUE) [%(default)s]")
    ap.add_argument("--sensor-noise", type=float, default=1.0, metavar="SCALE",
                    help="mpc --estimator ekf: the sensors' noise and bias times this (0: perfect sensors) "
                    "[%(default)s]")
    ap.add_argument("--jerk-weight", type=float, default=ControlProblem.jerk_weight, metavar="W",
                    help="weight of the mean squared jerk / J^2 in the objective [%(default)s]")
    ap.add_argument("--hessian", default="exact", metavar="{exact,limited-memory}", help="IPOPT's Hessian [%(default)s]")
    add_scenario_options(ap, case=False)
    ap.add_argument("--json", action="store_true", help="print exactly one JSON object")
    ap.add_argument("--out", type=path_arg, metavar="DIR",
                    help="write the histories (CSV) and the comparison plot (PNG), constant vs optimal; "
                    "metadata.json: the scenario, the options, the version and the generated models' hashes")
    ap.add_argument("--animate", action="store_true",
                    help="--model spatial: also write an animated GIF of the retraction in three dimensions into --out")
    ap.add_argument("--format", choices=FORMATS, default="csv",
                    help="--out's histories: CSV text, or numpy's compressed .npz (one array per column) [%(default)s]")
    ap.set_defaults(func=run)


def generated_names(args, links: int, profiled: bool = False) -> list[str]:
    """The generated modules a retraction study evaluates: the retraction model, and from the
    latched start the docking model too (the profiled ones for a profiled probe)."""
    if getattr(args, "model", "planar") == "spatial":
        return ["spatial_retraction", "spatial_docking"]
    kind = "_profiled" if profiled else ""
    return [f"retraction{kind}_n{links}"] + ([f"docking{kind}_n{links}"] if args.start == "latched" else [])


def _check_spatial(args) -> None:
    """ParameterError for what the spatial retraction does not fly yet."""
    if args.strategy == "mpc":
        raise ParameterError("--strategy mpc with --model spatial: the spatial retraction flies the constant rate "
                             "and the open-loop optimum so far (its closed loop is not built yet); use --strategy "
                             "constant or optimal")
    given = [flag for flag, on in (("--start mode", args.start != "latched"), ("--ensemble", bool(args.ensemble)),
                                   ("--extension", args.extension)) if on]
    if given:
        raise ParameterError(f"{given[0]} with --model spatial: the spatial retraction starts from the latched "
                             "state and reels in only; drop it")


def study_settings(args):
    """The checked settings of ``casadock retract``'s flags (also ``casadock sweep retract``'s):
    the scenario, the sources of its values, and the keywords of casadock.studies.retract
    after the scenario."""
    model = getattr(args, "model", "planar")
    if model == "spatial":
        _check_spatial(args)
    if getattr(args, "animate", False) and (model != "spatial" or args.out is None):
        raise ParameterError("--animate draws the spatial retraction into --out DIR: give --model spatial and --out")
    if args.torque is not None and args.strategy == "constant":
        raise ParameterError("--torque needs --strategy optimal or mpc: the constant rate flies no torque")
    for name, value, allowed in (("--strategy", args.strategy, STRATEGIES + ("mpc",)), ("--start", args.start, STARTS),
                                 ("--hessian", args.hessian, HESSIANS)):
        if value not in allowed:
            raise ParameterError(f"{name} must be one of {', '.join(allowed)}, not {value!r}")
    if args.torque is not None and not args.torque > 0:
        raise ParameterError(f"--torque = {args.torque:g} N m is out of range: must be > 0 N m")
    if args.strategy == "mpc":
        if args.start != "latched":
            raise ParameterError("--strategy mpc starts from the latched state: drop --start mode")
        if args.torque is None:
            args.torque = Bounds.torque  # the controller commands the torque too
    if not (math.isfinite(args.jerk_weight) and args.jerk_weight >= 0):
        raise ParameterError(f"--jerk-weight = {args.jerk_weight:g} is out of range: must be finite and >= 0")
    if args.workers != 1 and not args.ensemble and args.strategy != "mpc":
        raise ParameterError(f"--workers {args.workers} needs --ensemble K or --strategy mpc: only the ensemble's "
                             "and the plants' runs are parallel")
    check_workers(args.workers)
    if args.strategy != "mpc" and (section_values(args, "sensors") or args.estimator != "none"
                                   or args.sensor_noise != 1.0):
        raise ParameterError("--estimator, --sensor-noise and sensors.* need --strategy mpc")
    sc, sources = scenario_and_sources(args, "long", model=model, own=("sensors",))
    if args.strategy == "mpc":  # before any stage line
        check_uniform(sc)
    bounds = Bounds(rate=args.max_rate, acceleration=args.max_acceleration, jerk=args.max_jerk,
                    torque=args.torque if args.torque is not None else Bounds.torque, torque_rate=args.torque_rate)
    manoeuvre = Manoeuvre(args.initial, args.final, args.duration, args.intervals, bounds=bounds)
    problem = ControlProblem(extension=args.extension, torque=args.torque is not None, jerk_weight=args.jerk_weight)
    kwargs = dict(manoeuvre=manoeuvre, strategy=args.strategy, start=args.start, problem=problem,
                  solver=SolverOptions(hessian=args.hessian), mode_energy=args.mode_energy, samples=args.samples,
                  tolerance=args.tolerance)
    return sc, sources, kwargs


@naming_flags
def run(args) -> int:
    sc, sources, kwargs = study_settings(args)
    out = output_dir(args.out)
    prov = provenance("retract", args, sc, sources, generated_names(args, sc.probe.links, sc.probe.profile is not None))
    if args.strategy == "mpc":
        return _mpc(args, sc, kwargs["manoeuvre"], kwargs["problem"], kwargs["solver"], prov)
    if args.model == "spatial":
        return _spatial(args, sc, kwargs, prov, out)
    try:
        study = retract(sc, **kwargs, log=_say,
                        ensemble=args.ensemble, spread=args.spread, workers=args.workers)
    except RuntimeError as exc:
        interrupt.check()  # a signal that the solver turned into its failure
        if isinstance(exc, NumericalError):
            raise
        raise NumericalError(f"{str(exc).splitlines()[0]}; likely cause: the latched probe's equations blow up "
                             f"for these values (--duration {args.duration:g} s, {sc.probe.links} links, "
                             f"probe.bending_stiffness = {sc.probe.bending_stiffness:g} N m^2); try values nearer "
                             "the defaults or a looser --tolerance") from None
    summary = study.summary()
    if out:
        from ..report.plots import retraction_figure

        files = [f"retraction_constant.{args.format}", "retraction.png"]
        write_retraction_history(study.baseline, out / files[0], study.frequencies, fmt=args.format)
        if study.optimal is not None:
            files.append(f"retraction_optimal.{args.format}")
            write_retraction_history(study.optimal, out / files[-1], study.frequencies, fmt=args.format)
        retraction_figure(study, out / "retraction.png")
        write_metadata(out, {**prov, "summary": summary.to_json()}, files)
    if args.json:
        emit_json({**summary.to_json(), "provenance": prov})
    else:
        _print(summary)
    if study.result is None:  # the optimiser's failure: the summary above says how far it came
        progress.say(f"casadock retract: numerical failure: IPOPT did not solve the retraction's optimal control problem "
              f"({summary.status}); try more --intervals, a longer --duration or looser bounds")
        return 3
    return 0


def _spatial(args, sc, kwargs, prov, out) -> int:
    study = retract_spatial(sc, kwargs["manoeuvre"], args.strategy, problem=kwargs["problem"],
                            solver=kwargs["solver"], samples=args.samples, tolerance=args.tolerance, log=_say)
    summary = study.summary()
    shown = study.result if study.result is not None else study.baseline
    if out:
        from ..report.plots import spatial_retraction_figure

        files = [f"retraction_spatial_constant.{args.format}", f"retraction_spatial_families.{args.format}",
                 "retraction_spatial.png"]
        write_spatial_retraction_history(study.baseline, out / files[0], fmt=args.format)
        write_family_history(shown, out / files[1], fmt=args.format)
        if study.optimal is not None:
            files.append(f"retraction_spatial_optimal.{args.format}")
            write_spatial_retraction_history(study.optimal, out / files[-1], fmt=args.format)
        spatial_retraction_figure(study, out / files[2])
        if args.animate:
            from ..report.scene3d import retraction_animation

            with progress.stage("retract: animation"):
                files.append("retraction_3d.gif")
                retraction_animation(shown, sc, out / files[-1])
        write_metadata(out, {**prov, "summary": summary.to_json()}, files)
    if args.json:
        emit_json({**summary.to_json(), "provenance": prov})
    else:
        _print_single(summary)
        rows = [("start", summary.initial_vibration_energy_by_family_J)]
        if study.strategy == "optimal":
            rows.append(("end at the constant rate", summary.constant_rate_final_vibration_energy_by_family_J))
        rows.append(("end", summary.final_vibration_energy_by_family_J))
        for label, e in rows:
            if e is not None:
                print(f"  by family at the {label}: bending about y {e.bending_y:.4g} J, about z {e.bending_z:.4g} J, "
                      f"torsion {e.torsion:.4g} J")
    if study.result is None:
        progress.say(f"casadock retract: numerical failure: IPOPT did not solve the spatial retraction's optimal "
                     f"control problem ({summary.status}); try more --intervals, a longer --duration or looser bounds")
        return 3
    return 0


def _say(msg: str) -> None:
    """A stage's line on stderr (module-level: the closed loop's workers log through it)."""
    progress.say(f"casadock retract: {msg}")


def estimation_settings(args) -> Estimation:
    """--estimator, --sensor-noise and the sensors' [sensors] values, checked."""
    if args.estimator not in ESTIMATORS:
        raise ParameterError(f"--estimator must be one of {', '.join(ESTIMATORS)}, not {args.estimator!r}")
    if not (math.isfinite(args.sensor_noise) and 0 <= args.sensor_noise <= 1000):
        raise ParameterError(f"--sensor-noise = {args.sensor_noise:g} is out of range: must be >= 0 and <= 1000")
    values = section_values(args, "sensors")
    if args.estimator == "none" and (values or args.sensor_noise != 1.0):
        raise ParameterError("--sensor-noise and sensors.* need --estimator ekf: without an estimator the "
                             "controller reads the plant's state")
    return Estimation(args.estimator, sensors_from(values), args.sensor_noise)


def _mpc(args, sc, manoeuvre, problem, solver, prov) -> int:
    estimation = estimation_settings(args)
    bar = Progress("retract: plants")
    study = study_mpc(sc, manoeuvre, problem, solver, args.replan_every, args.plants, args.seed, workers=args.workers,
                      horizon=args.horizon or None, delay=args.delay, iterations=args.replan_iterations,
                      estimation=estimation, tolerance=args.tolerance, log=_say, progress=bar)
    bar.close()
    summary = study.summary()
    if args.json:
        emit_json({**summary.to_json(), "provenance": prov})
        return 0
    print(f"Retraction {summary.from_m:g} -> {summary.to_m:g} m in {summary.duration_s:g} s, receding-horizon "
          f"control on {summary.plants} plants (seed {summary.seed}), re-planning every "
          f"{summary.replan_every_s:g} s over a {summary.horizon_s:g} s window, each plan flown from "
          f"{summary.delay_s:g} s after its measurement")
    print(f"  E_vib(T) / constant rate: open-loop optimum applied blind {summary.blind_ratio_mean:.3f} +- "
          f"{summary.blind_ratio_std:.3f}; closed loop {summary.mpc_ratio_mean:.3f} +- {summary.mpc_ratio_std:.3f}")
    print(f"  re-plans: {summary.replans} of at most {summary.replan_iterations} IPOPT iterations "
          f"({summary.replan_ipopt_iterations} in all); previous plan kept {summary.kept_plans} times")
    e = summary.estimation_error
    if e is not None:
        print(f"  estimated state (EKF, sensor noise x {summary.sensor_noise:g}): E_vib's RMS error "
              f"{e.rms_J_mean:.3g} J on average ({e.relative_rms_mean:.1%} of its RMS), worst plant "
              f"{e.rms_J_max:.3g} J ({e.relative_rms_max:.1%}); from t = {UNRESOLVED_DECAY:g} s on "
              f"{e.settled_rms_J_mean:.3g} J ({e.settled_relative_rms_mean:.1%}); at the end {e.final_J_mean:.3g} J")
    print(f"  wall time per re-plan (this host): median {summary.solve_s_median:.3f} s, max "
          f"{summary.solve_s_max:.3f} s against the {summary.delay_s:g} s delay; real-time factor "
          f"{summary.real_time_factor:.2f}")
    return 0


def _print(s: RetractionStudySummary) -> None:
    _print_single(s)
    e = s.ensemble
    if e:
        print(f"  ensemble of {e.count} starts within a relative {e.spread:g} (E_vib at the end, mean +- std):")
        for name, label in (("constant_rate", "constant rate"), ("optimal", "optimal")):
            mean, std, sem = (getattr(e, f"{name}_final_vibration_energy_J_{k}") for k in ("mean", "std", "sem"))
            if mean is not None:
                print(f"    {label + ':':<15} {mean:.4g} +- {std:.2g} J (standard error {sem:.2g} J)")
        if e.ratio_of_means is not None:
            print(f"    ratio of the means: {e.ratio_of_means:.3f} +- {e.ratio_of_means_se:.3f} (standard error)")


def _print_single(s: RetractionStudySummary) -> None:
    print(f"Retraction {s.from_m:g} -> {s.to_m:g} m in {s.duration_s:g} s, {s.strategy} "
          f"({s.start} start): {s.status}")
    print(f"  vibration energy: {s.initial_vibration_energy_J:.4g} J at the start")
    print(f"  constant rate:    {s.constant_rate_final_vibration_energy_J:.4g} J at the end, peak mid-probe "
          f"acceleration {s.constant_rate_peak_mid_acceleration_m_s2:.4g} m/s^2")
    if s.strategy == "optimal":
        if s.final_vibration_energy_J is None:
            print(f"  optimal:          IPOPT failed ({s.status}); no profile")
            return
        print(f"  optimal:          {s.final_vibration_energy_J:.4g} J at the end "
              f"({s.optimisation.ratio_to_constant_rate:.3f} x constant rate), peak mid-probe acceleration "
              f"{s.peak_mid_acceleration_m_s2:.4g} m/s^2; IPOPT {s.ipopt_iterations} iterations, "
              f"{s.solve_s:.1f} s")
