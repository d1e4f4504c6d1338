#!/usr/bin/env python3
"""Agents that teach each other, measured (docs/results.md).

Teaches appearance_distance with the real teachers on the tune side of the
generated suite (seeds 1 and 2, every scenario, one `monocle run` per clip,
its state carried from run to run with --learned-state), then runs it
without learning (`learn: false`) on report-side clips it never saw, and
prints per clip its median distance error against the labels, the error
"before learning" (the median of the training clips' label distances said
on every frame: what an agent that learnt the distances but nothing of
their appearance would say; the untrained agent itself says nothing), the
frames it calls an obstacle that no teacher does, and draws the error over
the frames of one tour as an SVG.

    tools/appearance-distance-demo.py [--build build] [--scenarios build/scenarios]
        [--teachers optical_flow,floor_detection,appearance_variation] [--svg docs/img/appearance_distance.error.svg]

Standard library only. build/scenarios comes from `build/bin/scenegen --out build/scenarios`.
"""
import argparse
import csv
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TEACHERS = ("optical_flow", "floor_detection", "appearance_variation")


def ontology(teachers, learn, extra):
    with open(os.path.join(ROOT, "config", "ontology.yaml")) as f:
        lines = f.read().splitlines()
    # The repository's ontology without its (disabled) appearance_distance entry.
    kept, skipping = [], False
    for line in lines:
        if re.match(r"^  [a-z_]+:\s*$", line):
            skipping = line.strip() == "appearance_distance:"
        if not skipping:
            kept.append(line)
    text = "\n".join(kept) + "\n"
    return text + (
        "\n  appearance_distance:\n    enabled: true\n    params:\n"
        f"      teachers: {teachers}\n      learn: {'true' if learn else 'false'}\n"
        + "".join(f"      {key}: {value}\n" for key, value in extra))


def run(monocle, config, clip_dir, out, state):
    subprocess.run([monocle, "run", "--config", config, "--source",
                    os.path.join(clip_dir, "video.avi"), "--imu", os.path.join(clip_dir, "imu.csv"),
                    "--camera", os.path.join(clip_dir, "camera.yaml"), "--out", out, "--quiet",
                    "--learned-state", state], check=True)


def labels(clip_dir):
    with open(os.path.join(clip_dir, "labels.csv")) as f:
        return {int(r["frame"]): (float(r["distance_m"]) if r["distance_m"] else None,
                                  r["obstacle"] == "1") for r in csv.DictReader(f)}


def frames(decisions):
    with open(decisions) as f:
        return [json.loads(line) for line in f]


def median_or_none(values):
    return statistics.median(values) if values else None


def svg(path, title, series, ylabel, xlabel="frame", xstep=20):
    """series: [(name, colour, [(x, y or None)])] drawn as polylines."""
    width, height, left, bottom, top, right = 720, 300, 60, 40, 30, 170
    xs = [x for _, _, points in series for x, y in points if y is not None]
    ys = [y for _, _, points in series for x, y in points if y is not None]
    x0, x1 = min(xs), max(xs)
    y1 = max(ys) * 1.05
    def px(x):
        return left + (x - x0) / max(1, x1 - x0) * (width - left - right)
    def py(y):
        return height - bottom - y / y1 * (height - bottom - top)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="sans-serif" font-size="12">',
           f'<rect width="{width}" height="{height}" fill="white"/>',
           f'<text x="{left}" y="18" font-size="14">{title}</text>']
    for i in range(6):
        y = y1 * i / 5
        out.append(f'<line x1="{left}" x2="{width - right}" y1="{py(y):.1f}" y2="{py(y):.1f}" '
                   'stroke="#ddd"/>')
        out.append(f'<text x="{left - 6}" y="{py(y) + 4:.1f}" text-anchor="end">{y:.1f}</text>')
    out.append(f'<text x="14" y="{(height - bottom + top) / 2:.0f}" '
               f'transform="rotate(-90 14 {(height - bottom + top) / 2:.0f})" '
               f'text-anchor="middle">{ylabel}</text>')
    out.append(f'<text x="{(left + width - right) / 2:.0f}" y="{height - 8}" '
               f'text-anchor="middle">{xlabel}</text>')
    for i in range(0, int(x1) + 1, xstep):
        out.append(f'<text x="{px(i):.1f}" y="{height - bottom + 16}" '
                   f'text-anchor="middle">{i}</text>')
    for n, (name, colour, points) in enumerate(series):
        runs, current = [], []
        for x, y in points:
            if y is None:
                if current:
                    runs.append(current)
                current = []
            else:
                current.append(f"{px(x):.1f},{py(min(y, y1)):.1f}")
        if current:
            runs.append(current)
        for r in runs:
            out.append(f'<polyline fill="none" stroke="{colour}" stroke-width="1.8" '
                       f'points="{" ".join(r)}"/>')
        ly = top + 16 * n + 10
        out.append(f'<line x1="{width - right + 10}" x2="{width - right + 30}" y1="{ly}" '
                   f'y2="{ly}" stroke="{colour}" stroke-width="2"/>')
        out.append(f'<text x="{width - right + 35}" y="{ly + 4}">{name}</text>')
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--scenarios", default=None)
    parser.add_argument("--teachers", default="optical_flow,floor_detection,appearance_variation")
    parser.add_argument("--svg", default=None)
    parser.add_argument("--tour", default="mixed_tour-s3", help="the clip the SVG shows")
    parser.add_argument("--param", action="append", default=[],
                        help="KEY=VALUE: another appearance_distance parameter")
    parser.add_argument("--keep", default=None, help="copy the told clips' decisions here")
    parser.add_argument("--experience-svg", default=None,
                        help="also draw the tour's median error after each taught clip here")
    parser.add_argument("--only", default=None,
                        help="only the clips of this scenario (e.g. mixed_tour), taught and told")
    args = parser.parse_args()
    monocle = os.path.join(args.build, "bin", "monocle")
    scenarios = args.scenarios or os.path.join(args.build, "scenarios")
    clips = sorted(c for c in os.listdir(scenarios)
                   if os.path.isdir(os.path.join(scenarios, c))
                   and (args.only is None or c.rsplit("-s", 1)[0] == args.only))
    train = [c for c in clips if c.endswith(("-s1", "-s2"))]
    test = [c for c in clips if c.endswith(("-s3", "-s4"))]
    work = tempfile.mkdtemp(prefix="appearance-distance-")
    try:
        # The ontology refers to its calibration by a path relative to itself.
        shutil.copy(os.path.join(ROOT, "config", "calibration.yaml"), work)
        for name, learn in (("learn", True), ("frozen", False)):
            with open(os.path.join(work, name + ".yaml"), "w") as f:
                f.write(ontology(args.teachers, learn,
                                 [p.split("=", 1) for p in args.param]))
        state = os.path.join(work, "state")
        taught = []
        experience = []  # (frames taught so far, the tour's median error then)
        frames_taught = 0
        tour_dir = os.path.join(scenarios, args.tour)
        for clip in train:
            run(monocle, os.path.join(work, "learn.yaml"), os.path.join(scenarios, clip),
                os.path.join(work, "train.jsonl"), state)
            taught += [d for d, _ in labels(os.path.join(scenarios, clip)).values() if d]
            frames_taught += len(frames(os.path.join(work, "train.jsonl")))
            if args.experience_svg:
                # Frozen (learn: false) on the untaught tour: the state is read, not changed.
                out = os.path.join(work, "experience.jsonl")
                run(monocle, os.path.join(work, "frozen.yaml"), tour_dir, out, state)
                truth = labels(tour_dir)
                errs = [abs(f["agents"]["appearance_distance"]["distance_m"] - truth[f["frame"]][0])
                        for f in frames(out)
                        if truth[f["frame"]][0] is not None
                        and f["agents"]["appearance_distance"]["confidence"] >= 0.05
                        and f["agents"]["appearance_distance"].get("distance_m") is not None]
                experience.append((frames_taught, median_or_none(errs)))
                print(f"after {frames_taught} frames taught ({clip}): {args.tour} median error "
                      f"{'-' if not errs else round(statistics.median(errs), 3)} m over "
                      f"{len(errs)} answered frames")
        constant = statistics.median(taught)
        if args.experience_svg:
            tour_truth = [d for d, _ in labels(tour_dir).values() if d is not None]
            before = statistics.median(abs(constant - d) for d in tour_truth)
            svg(args.experience_svg,
                f"{args.tour}, never taught: median distance error as appearance_distance learns",
                [("learner", "#d62728", experience),
                 ("before learning (constant)", "#7f7f7f",
                  [(x, before) for x, _ in experience])],
                "median |error| (m)", xlabel="frames taught (seeds 1-2, one clip after another)",
                xstep=500)
        print(f"taught by {args.teachers} on {len(train)} clips (seeds 1, 2); constant "
              f"(median training label) {constant:.2f} m")
        print("clip | labelled | answered | median error before (constant) | after | "
              "obstacle frames the learner calls and no teacher does (of them truly obstacle)")
        errors_all, before_all, teacher_all = [], [], []
        for clip in test:
            clip_dir = os.path.join(scenarios, clip)
            out = os.path.join(work, clip + ".jsonl")
            run(monocle, os.path.join(work, "frozen.yaml"), clip_dir, out, state)
            truth = labels(clip_dir)
            if args.keep:
                os.makedirs(args.keep, exist_ok=True)
                shutil.copy(out, args.keep)
            errors, before, alone, alone_right, answered = [], [], 0, 0, 0
            series_learner, series_constant, series_best_teacher = [], [], []
            for frame in frames(out):
                distance, obstacle = truth[frame["frame"]]
                learner = frame["agents"]["appearance_distance"]
                said = learner.get("distance_m") if learner["confidence"] >= 0.05 else None
                if distance is not None:
                    before.append(abs(constant - distance))
                    if said is not None:
                        answered += 1
                        errors.append(abs(said - distance))
                if said is not None and learner["obstacle"] and not any(
                        frame["agents"][t]["obstacle"] and frame["agents"][t]["confidence"] >= 0.05
                        for t in TEACHERS if t in frame["agents"]):
                    alone += 1
                    alone_right += 1 if obstacle else 0
                series_learner.append((frame["frame"], abs(said - distance)
                                       if said is not None and distance is not None else None))
                series_constant.append((frame["frame"], abs(constant - distance)
                                        if distance is not None else None))
                teacher_errors = [abs(frame["agents"][t]["distance_m"] - distance)
                                  for t in TEACHERS if distance is not None
                                  and frame["agents"][t].get("distance_m") is not None
                                  and frame["agents"][t]["confidence"] >= 0.05]
                series_best_teacher.append((frame["frame"], min(teacher_errors)
                                            if teacher_errors else None))
                if teacher_errors:
                    teacher_all.append(min(teacher_errors))
            errors_all += errors
            before_all += before
            b, a = median_or_none(before), median_or_none(errors)
            print(f"{clip} | {len(before)} | {answered} | {b if b is None else round(b, 3)} | "
                  f"{a if a is None else round(a, 3)} | {alone} ({alone_right})")
            if args.svg and clip == args.tour:
                svg(args.svg, f"{clip}: distance error, appearance_distance taught on seeds 1-2",
                    [("after learning", "#d62728", series_learner),
                     ("before (constant)", "#7f7f7f", series_constant),
                     ("best teacher", "#1f77b4", series_best_teacher)], "|error| (m)")
        print(f"all report-side clips: median error before {statistics.median(before_all):.3f} m, "
              f"after {statistics.median(errors_all):.3f} m over {len(errors_all)} answered of "
              f"{len(before_all)} labelled frames; the most accurate answering teacher's "
              f"error (an oracle's pick) {statistics.median(teacher_all):.3f} m over "
              f"{len(teacher_all)} frames")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
