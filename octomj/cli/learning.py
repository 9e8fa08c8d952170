"""The command line's controller-making and stability commands: ``octomj train``,
``evaluate``, ``optimize``, ``run TASK --policy`` and ``bench --stability`` (argument
parsing and printing only; the work is in :mod:`octomj.learning` and
:mod:`octomj.bench.stability`)."""

from __future__ import annotations

import json
import signal
import sys
from pathlib import Path

from ..errors import UsageError
from ..io import json_safe

EXIT_FAILED_RUNS = 1  # no trial of a study finished


def fmt(v) -> str:
    """A value as the command line prints it: booleans and None in lower case, floats to
    three significant digits."""
    if isinstance(v, bool) or v is None:
        return str(v).lower()
    if isinstance(v, float):
        return f"{v:.3g}"
    return str(v)


def add_learning_parsers(sub) -> None:
    """The ``train``, ``optimize`` and ``evaluate`` subcommands."""
    tr = sub.add_parser(
        "train", help="reinforcement learning on an environment (Stable-Baselines3)",
        description="Train a policy on TASK's environment (reach, fetch, swim, crawl) into "
        "DIR: policy.zip, policy.json, progress.csv, TensorBoard events, checkpoints/, "
        "evaluations.csv (held-out episodes along the way) and learning_curve.png. Hyperparameters: octomj/learning/hyperparams/TASK.toml "
        "or --hyperparams. Ctrl-C saves the latest state and exits 130; --resume goes on.")
    tr.add_argument("task")
    tr.add_argument("--algo", default="ppo", help="ppo (default) or sac")
    tr.add_argument("--action-level", default="cns",
                    help="cns (default), muscle or gait (swim and crawl: the scripted gait "
                         "with a learned correction per arm)")
    tr.add_argument("--action-scale", default=None,
                    help="native: the environment's box, activations in [0, 1] (default, "
                    "measured to learn better; with --resume the run's own); symmetric: "
                    "actions in [-1, 1]")
    tr.add_argument("--steps", type=int, default=100_000, help="environment steps in all")
    tr.add_argument("--envs", type=int, default=2,
                    help="worlds stepped in parallel: one process each, or one batch with "
                    "--backend warp (default 2)")
    tr.add_argument("--seed", type=int, default=0)
    tr.add_argument("--backend", default="mujoco",
                    help="mujoco: MuJoCo C, one world per process (default); warp: all "
                    "--envs worlds in one MuJoCo Warp batch (the warp extra; a GPU)")
    tr.add_argument("--device", help="Warp's device with --backend warp (cuda:0, cpu; "
                    "default: Warp's own)")
    tr.add_argument("--checkpoint-steps", type=int, default=50_000)
    tr.add_argument("--eval-steps", type=int, default=50_000,
                    help="evaluate the policy on held-out episodes every N steps into "
                    "evaluations.csv (default 50000; 0: never)")
    tr.add_argument("--eval-episodes", type=int, default=20,
                    help="episodes of each evaluation (default 20: the first of evaluate's "
                    "held-out seeds)")
    tr.add_argument("--hyperparams", metavar="FILE.toml")
    tr.add_argument("--gait", metavar="SCENARIO",
                    help="with --action-level gait: correct this scenario's gait (its "
                    "[controller], e.g. an optimised gait's best.toml) instead of the task's "
                    "own; the policy keeps the table")
    tr.add_argument("--segments", type=int, help="segments per arm (default 20)")
    tr.add_argument("--out", help="output folder (default runs/train_TASK_ALGO_LEVEL_sSEED)")
    tr.add_argument("--resume", action="store_true",
                    help="continue the run in --out from its latest checkpoint")

    op = sub.add_parser(
        "optimize", help="optimise a scenario's controller and configuration values (CMA-ES)",
        description="Black-box optimisation over runs of SCENARIO with optuna's CMA-ES "
        "sampler into DIR: study.journal (resumable: the same command goes on), trials.csv, "
        "best.toml (a scenario file for octomj run) and optimization.png. Ctrl-C keeps every "
        "finished trial.")
    op.add_argument("scenario", help="scenario name or TOML path")
    op.add_argument("--param", action="append", default=[], metavar="KEY=LOW:HIGH",
                    help="a value to optimise: controller.FIELD (the [controller] table; "
                    "controller.commands.0.FIELD for a schedule) or a --set key")
    op.add_argument("--metric", help="the metric to optimise (default: the scenario's "
                    "headline)")
    way = op.add_mutually_exclusive_group()
    way.add_argument("--maximize", action="store_true", default=None)
    way.add_argument("--minimize", action="store_false", dest="maximize")
    op.add_argument("--trials", type=int, default=50)
    op.add_argument("--workers", type=int, default=1,
                    help="trials run at once, one process each (default 1)")
    op.add_argument("--duration", type=float, help="simulated seconds per trial")
    op.add_argument("--seed", type=int, default=0, help="the sampler's seed")
    op.add_argument("--ray", metavar="ADDRESS", help="run the trials as Ray tasks")
    op.add_argument("--out", help="output folder (default runs/optimize_SCENARIO)")

    ev = sub.add_parser("evaluate", help="a trained policy's success rate and return",
                        description="Run the policy in DIR on held-out episodes (seeds "
                        "1000000 on, never used in training) and write DIR/evaluation.json; "
                        "--scripted runs the task's scripted controller (its scenario's) on "
                        "the same episodes instead.")
    ev.add_argument("task")
    who = ev.add_mutually_exclusive_group(required=True)
    who.add_argument("--policy", metavar="DIR")
    who.add_argument("--scripted", action="store_true",
                     help="the task's scenario controller, aimed at each episode's goal")
    ev.add_argument("--episodes", type=int, default=100)
    ev.add_argument("--checkpoint", type=int, metavar="STEPS",
                    help="with --policy: the run's checkpoint at STEPS steps (its weights "
                    "and that step's observation normalisation) into "
                    "DIR/evaluation_STEPS.json, instead of the latest policy")
    ev.add_argument("--out", help="with --scripted: the folder for evaluation.json "
                    "(default runs/scripted_TASK)")
    ev.add_argument("--scenario", metavar="FILE",
                    help="with --scripted: the scenario (name or TOML path) whose "
                    "controller runs, instead of the task's own")


def _interrupted(exc: KeyboardInterrupt, what: str, kept: str) -> int:
    """The line and exit status (128 + the signal) of a long command a signal stopped; the
    library raises KeyboardInterrupt(signum) once it has saved its state."""
    signum = exc.args[0] if exc.args and isinstance(exc.args[0], int) else signal.SIGINT
    print(f"octomj: {what} interrupted by {signal.Signals(signum).name}: {kept}",
          file=sys.stderr)
    return 128 + int(signum)


def _policy_task(task: str, folder: str) -> None:
    """UsageError unless the policy in ``folder`` was trained on ``task``."""
    meta = Path(folder) / "policy.json"
    if meta.exists():
        trained = json.loads(meta.read_text()).get("task")
        if trained != task.lower():
            raise UsageError(f"--policy {folder}: trained on {trained!r}, not {task!r}")


def run_policy(args) -> int:
    from ..learning.policy import EVAL_SEED, replay
    from ..learning.train import one_torch_thread

    _policy_task(args.scenario, args.policy)
    one_torch_thread()
    given = [k for k in ("duration", "set") if getattr(args, k)]
    if given:
        raise UsageError(f"--{given[0]}: not with --policy (the episode is the task's own)")
    out = Path(args.out) if args.out else Path("runs") / f"{args.scenario}_policy"
    seed = EVAL_SEED if args.seed == 0 else args.seed
    m = replay(args.policy, out, seed=seed, video=not args.no_video)
    shown = {k: v for k, v in m.items() if k in ("return", "success", "tip_target_distance_m",
                                                 "object_mouth_distance_m", "speed_along_m_s",
                                                 "diverged")}
    print(f"{m['task']} (policy {args.policy}, seed {seed}): "
          + ", ".join(f"{k}={fmt(v)}" for k, v in shown.items()) + f" -> {out}")
    return 0


def policy_stepper(args):
    """The policy episode ``octomj view TASK --policy DIR`` shows."""
    from ..learning.policy import EVAL_SEED, PolicyStepper

    _policy_task(args.scenario, args.policy)
    given = [k for k in ("duration", "set") if getattr(args, k)]
    if given:
        raise UsageError(f"--{given[0]}: not with --policy (the episode is the task's own)")
    return PolicyStepper(args.policy, seed=EVAL_SEED if args.seed == 0 else args.seed)


def cmd_train(args) -> int:
    from ..learning.train import TrainConfig, train

    cfg = TrainConfig(task=args.task.lower(), algo=args.algo, action_level=args.action_level,
                      steps=args.steps, envs=args.envs, seed=args.seed,
                      action_scale=args.action_scale, checkpoint_steps=args.checkpoint_steps,
                      eval_steps=args.eval_steps, eval_episodes=args.eval_episodes,
                      backend=args.backend, device=args.device,
                      hyperparams=args.hyperparams, n_segments=args.segments,
                      gait=args.gait).check()
    out = Path(args.out) if args.out else Path("runs") / (
        f"train_{cfg.task}_{cfg.algo}_{cfg.action_level}_s{cfg.seed}")
    try:
        meta = train(cfg, out, resume=args.resume)
    except KeyboardInterrupt as exc:
        return _interrupted(exc, "training", f"the latest state is saved in {out} (--resume "
                            "continues it)")
    print(f"{cfg.task} ({cfg.action_level}, {cfg.algo}): {meta['steps']} steps -> {out}")
    return 0


def cmd_optimize(args) -> int:
    from ..learning.optimize import optimize

    name = Path(args.scenario).stem if args.scenario.endswith(".toml") else args.scenario
    out = Path(args.out) if args.out else Path("runs") / f"optimize_{name}"
    try:
        r = optimize(args.scenario, args.param, out, metric=args.metric,
                     maximize=args.maximize, trials=args.trials, workers=args.workers,
                     duration=args.duration, seed=args.seed, ray=args.ray)
    except KeyboardInterrupt as exc:
        return _interrupted(exc, "optimisation", f"the finished trials are kept in {out} "
                            "(the same command resumes)")
    if r["best_value"] is None:
        print(f"octomj: no trial finished -> {out}")
        return EXIT_FAILED_RUNS
    values = ", ".join(f"{k}={fmt(v)}" for k, v in r["best_params"].items())
    print(f"best of {r['trials']} trials: {fmt(r['best_value'])} with {values} -> "
          f"{r['best_file']}")
    return 0


def cmd_evaluate(args) -> int:
    from ..learning.policy import evaluate, evaluation_file

    if args.episodes < 1:
        raise UsageError(f"--episodes {args.episodes}: expected an integer >= 1")
    if args.scripted:
        from ..learning.policy import SCRIPTED_TASKS

        if args.task.lower() not in SCRIPTED_TASKS:
            raise UsageError(f"--scripted with task {args.task!r}: expected one of "
                             f"{', '.join(SCRIPTED_TASKS)} (the tasks whose scenario "
                             "controller acts through the environment's muscle level)")
        if args.checkpoint is not None:
            raise UsageError("--checkpoint goes with --policy (a trained run's checkpoint)")
        args.policy = args.out or f"runs/scripted_{args.task.lower()}"
        s = evaluate(args.policy, args.episodes, scripted=args.task.lower(),
                     scenario=args.scenario)
    else:
        if args.out:
            raise UsageError("--out goes with --scripted (a policy's evaluation is written "
                             "into its folder)")
        if args.scenario:
            raise UsageError("--scenario goes with --scripted (a trained policy brings its "
                             "own controller)")
        from ..learning.train import one_torch_thread

        _policy_task(args.task, args.policy)
        one_torch_thread()
        s = evaluate(args.policy, args.episodes, checkpoint=args.checkpoint)
    extra = "".join(f", {k} {fmt(s[k])}" for k in s if k.endswith("_median"))
    print(f"{s['task']}: success {100 * s['success_rate']:.0f} % of {s['episodes']} held-out "
          f"episodes, return {s['return_mean']:.1f} +- {s['return_sd']:.1f}{extra}, "
          f"{s['diverged']} diverged -> "
          f"{Path(args.policy) / evaluation_file(s.get('checkpoint_steps'))}")
    return 0


def parse_episodes(text: str | None, tasks, default: int) -> dict[str, int]:
    """``--episodes``: one count for every task, or ``TASK=N,...`` (tasks not named keep
    ``default``); UsageError naming the part that is not a positive integer or a task."""
    out = dict.fromkeys(tasks, default)
    if text is None:
        return out
    parts = [p.strip() for p in text.split(",")]
    if len(parts) == 1 and "=" not in parts[0]:
        parts = [f"{t}={parts[0]}" for t in tasks]
    for part in parts:
        task, _, n = part.partition("=")
        if task not in out or not n.isdigit() or int(n) < 1:
            raise UsageError(f"--episodes {text!r}: expected a positive integer or "
                             f"TASK=N,... with TASK one of {', '.join(tasks)} ({part!r})")
        out[task] = int(n)
    return out


def bench_stability(args) -> int:
    """``octomj bench --stability``: the divergence table (Markdown, or JSON)."""
    from ..bench.stability import format_stability, run_stability

    from ..env import TASKS

    episodes = parse_episodes(args.episodes, TASKS, 2 if args.quick else 100)

    def progress(cell):
        print(f"{cell.task} {cell.level} {cell.policy}: {cell.diverged} of {cell.episodes} "
              f"diverged ({cell.wall_s:.0f} s)", file=sys.stderr, flush=True)

    result = run_stability(episodes, progress=progress, air=not args.quick,
                           time_limit=0.2 if args.quick else None)
    print(json.dumps(json_safe(result), allow_nan=False) if args.json
          else format_stability(result))
    sys.stdout.flush()
    return 0


LEARNING_COMMANDS = {"train": cmd_train, "evaluate": cmd_evaluate, "optimize": cmd_optimize}
