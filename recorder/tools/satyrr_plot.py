#!/usr/bin/python3
"""satyrr_plot BAG [--out DIR]: PNG plots of a recorded run (python3-matplotlib).
satyrr_plot --experiment DIR: the experiment harness's figures (satyrr_experiment --out DIR).

Reads the bag through `satyrr_bag export --csv` (the same CSV files the experiment harness
reads; --csv DIR uses an export that exists already) and writes into DIR (default
BAG/plots):
  velocity.png      robot velocity actual vs desired, and the commanded velocity
  pitch.png         body pitch
  yaw_rate.png      yaw rate actual vs commanded
  torques.png       wheel and hip torques
  safety_state.png  the supervisor's safety state over time
  link.png          command one-way latency (robot's echo) and loss over time, both directions
  pilot.png         the pilot's lean (p_x) and the torso actuators' spring force (HmiState)
A plot whose topic is not in the bag is skipped with a line on stderr.
--experiment DIR reads DIR/runs.csv, DIR/courses.csv and the per-run traces DIR/runs/*.csv
and writes into DIR (or --out):
  paths.png         the robot's paths over each course with the cones and the finish line,
                    true (solid) and wheel odometry (dotted), one panel per combination
                    (like the paper's odometry figure)
  single_run.png    one run per mapping on the cone course with the HMI (else the first
                    run with a trace): actual vs desired speed and position, pitch, wheel
                    torques, pilot CoM (CoP) and lean (like the paper's single-run figure)
  ct.png            CT mean per combination with min/max bars and the failed runs
Exit 0, or 1 when the bag cannot be exported (or DIR holds no runs.csv), 2 on a bad command line.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SAFETY_STATES = ["IDLE", "BALANCING", "TELEOPERATED", "DEGRADED", "SAFE_STOP", "FALLEN", "FAULTED", "ESTOPPED"]


def read_csv(path):
    """Columns of a CSV file as lists of floats (text values stay text)."""
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        return None
    cols = {name: [] for name in rows[0]}
    for r in rows[1:]:
        for name, v in zip(rows[0], r):
            try:
                cols[name].append(float(v))
            except ValueError:
                cols[name].append(v)
    return cols


def times(cols, t0):
    return [(t - t0) * 1e-9 for t in cols["recv_stamp_realtime_ns"]]


def save(fig, out, name, written):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    written.append(path)


def find_satyrr_bag(given):
    if given:
        return given
    here = os.path.dirname(os.path.realpath(__file__))
    for cand in (os.path.join(here, "satyrr_bag"), shutil.which("satyrr_bag")):
        if cand and os.access(cand, os.X_OK):
            return cand
    sys.exit("satyrr_plot: satyrr_bag not found (next to this script or on PATH); give --satyrr-bag")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bag", nargs="?", help="bag folder (or .db3 file)")
    ap.add_argument("--experiment", help="a satyrr_experiment --out folder: its figures")
    ap.add_argument("--out", help="folder for the PNGs (default BAG/plots)")
    ap.add_argument("--csv", help="use this existing `satyrr_bag export --csv` folder")
    ap.add_argument("--satyrr-bag", help="path of satyrr_bag")
    a = ap.parse_args()
    if a.experiment:
        written = plot_experiment(a.experiment, a.out or a.experiment)
        for p in written:
            print(p)
        return 0 if written else 1
    if not a.bag:
        ap.error("a bag folder or --experiment DIR is required")
    out = a.out or os.path.join(a.bag.rstrip("/"), "plots")
    os.makedirs(out, mode=0o700, exist_ok=True)
    tmp = None
    csv_dir = a.csv
    if not csv_dir:
        tmp = tempfile.mkdtemp(prefix="satyrr_plot_")
        csv_dir = os.path.join(tmp, "csv")
        r = subprocess.run([find_satyrr_bag(a.satyrr_bag), "export", "--csv", csv_dir, a.bag],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if r.returncode != 0:
            sys.stderr.write(r.stderr)
            sys.exit(1)
    try:
        written = plot_all(csv_dir, out)
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)
    for p in written:
        print(p)
    return 0


def topic_csv(csv_dir, topic):
    """The CSV of a robot's topic (satyrr_bag export names it after the DDS topic,
    rt/<robot>/<topic> -> rt_<robot>_<topic>.csv). A bag of several robots: the first robot
    in name order, said on stderr."""
    suffix = "_" + topic + ".csv"
    found = sorted(f for f in os.listdir(csv_dir) if f.startswith("rt_") and f.endswith(suffix))
    if not found:
        return os.path.join(csv_dir, "rt_" + topic + ".csv")  # absent: read_csv says so
    if len(found) > 1:
        sys.stderr.write("satyrr_plot: %d robots' %s in the bag, plotting %s\n"
                         % (len(found), topic, found[0]))
    return os.path.join(csv_dir, found[0])


def plot_all(csv_dir, out):
    rs = read_csv(topic_csv(csv_dir, "robot_state"))
    cmd = read_csv(topic_csv(csv_dir, "teleop_command"))
    hmi = read_csv(topic_csv(csv_dir, "hmi_state"))
    link = read_csv(topic_csv(csv_dir, "link_stats"))
    firsts = [c["recv_stamp_realtime_ns"][0] for c in (rs, cmd, hmi, link) if c]
    if not firsts:
        sys.stderr.write("satyrr_plot: the bag holds none of RobotState, TeleopCommand, HmiState, LinkStats\n")
        return []
    t0 = min(firsts)
    written = []
    if rs:
        t = times(rs, t0)
        fig, ax = plt.subplots(figsize=(9, 4))
        ax.plot(t, rs["velocity_mps"], label="actual velocity_mps")
        ax.plot(t, rs["velocity_des_mps"], label="desired velocity_des_mps")
        if cmd:
            ax.plot(times(cmd, t0), cmd["forward_velocity_mps"], label="commanded forward_velocity_mps", alpha=0.6)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("velocity [m/s]")
        ax.set_title("Velocity: actual vs desired")
        ax.legend()
        ax.grid(True)
        save(fig, out, "velocity.png", written)

        fig, ax = plt.subplots(figsize=(9, 4))
        ax.plot(t, [v * 57.29577951308232 for v in rs["pitch_rad"]])
        ax.set_xlabel("time [s]")
        ax.set_ylabel("pitch [deg]")
        ax.set_title("Body pitch")
        ax.grid(True)
        save(fig, out, "pitch.png", written)

        fig, ax = plt.subplots(figsize=(9, 4))
        ax.plot(t, rs["yaw_rate_radps"], label="actual yaw_rate_radps")
        if cmd:
            ax.plot(times(cmd, t0), cmd["yaw_rate_radps"], label="commanded yaw_rate_radps", alpha=0.6)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("yaw rate [rad/s]")
        ax.set_title("Yaw rate")
        ax.legend()
        ax.grid(True)
        save(fig, out, "yaw_rate.png", written)

        fig, ax = plt.subplots(figsize=(9, 4))
        for col in ("wheel_torque_nm[0]", "wheel_torque_nm[1]", "hip_torque_nm[0]", "hip_torque_nm[1]"):
            ax.plot(t, rs[col], label=col)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("torque [N m]")
        ax.set_title("Wheel and hip torques")
        ax.legend()
        ax.grid(True)
        save(fig, out, "torques.png", written)

        fig, ax = plt.subplots(figsize=(9, 3.5))
        ax.step(t, rs["safety_state"], where="post")
        ax.set_yticks(range(len(SAFETY_STATES)))
        ax.set_yticklabels(SAFETY_STATES)
        ax.set_xlabel("time [s]")
        ax.set_title("Safety state")
        ax.grid(True)
        save(fig, out, "safety_state.png", written)
    else:
        sys.stderr.write("satyrr_plot: no RobotState: velocity, pitch, yaw rate, torques, safety state skipped\n")

    if rs or link:
        fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        if rs:
            lat_t, lat = [], []
            for i, valid in enumerate(rs["echo.valid"]):
                if valid == 1.0:
                    lat_t.append((rs["recv_stamp_realtime_ns"][i] - t0) * 1e-9)
                    lat.append((rs["echo.receive_stamp_realtime_ns"][i] - rs["echo.send_stamp_realtime_ns"][i]) * 1e-6)
            ax1.plot(lat_t, lat, ".", markersize=2, label="command one-way (robot echo: t2 - t1)")
        if link:
            for side, name in ((0.0, "HMI's view of the state link"), (1.0, "robot's view of the command link")):
                idx = [i for i, s in enumerate(link["side"]) if s == side]
                lt = [(link["recv_stamp_realtime_ns"][i] - t0) * 1e-9 for i in idx]
                ax1.plot(lt, [link["rx.one_way.p50_ms"][i] for i in idx], label="p50 one-way, " + name)
                ax2.plot(lt, [link["rx.loss_percent_window"][i] for i in idx], label=name)
        ax1.set_ylabel("latency [ms]")
        ax1.set_title("Command latency and loss")
        ax1.legend(fontsize=8)
        ax1.grid(True)
        ax2.set_xlabel("time [s]")
        ax2.set_ylabel("loss in window [%]")
        ax2.legend(fontsize=8)
        ax2.grid(True)
        save(fig, out, "link.png", written)

    if hmi:
        t = times(hmi, t0)
        fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        ax1.plot(t, hmi["torso_px_m"], label="torso_px_m (lean)")
        ax1.plot(t, hmi["p_x_input_m"], label="p_x_input_m (mapping input)")
        ax1.set_ylabel("lean [m]")
        ax1.set_title("Pilot's lean and spring force")
        ax1.legend()
        ax1.grid(True)
        ax2.plot(t, hmi["actuator_force_n[0]"], label="actuator_force_n[0]")
        ax2.plot(t, hmi["actuator_force_n[1]"], label="actuator_force_n[1]")
        ax2.set_xlabel("time [s]")
        ax2.set_ylabel("force [N]")
        ax2.legend()
        ax2.grid(True)
        save(fig, out, "pilot.png", written)
    else:
        sys.stderr.write("satyrr_plot: no HmiState: pilot plot skipped\n")
    return written


def read_rows(path):
    """A CSV file as a list of dicts (text), or None."""
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def draw_course(ax, course):
    for c in course["cones"]:
        ax.add_patch(plt.Circle((c[0], c[1]), course["cone_radius_m"], color="orange", zorder=3))
        ax.add_patch(plt.Circle((c[0], c[1]), course["cone_radius_m"] + course["footprint_radius_m"], color="orange",
                                fill=False, linestyle=":", zorder=3))
    ax.axvline(course["finish_x_m"], color="k", linewidth=2)
    ax.axvline(0.0, color="gray", linewidth=1, linestyle="--")
    ax.set_xlim(-0.5, course["finish_x_m"] + 1.0)
    ax.set_ylim(course["region_y_m"][0], course["region_y_m"][1])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True)


def read_courses(path):
    courses = {}
    for r in read_rows(path) or []:
        c = courses.setdefault(r["course"], {"cones": [], "cone_radius_m": float(r["cone_radius_m"]),
                                             "footprint_radius_m": float(r["footprint_radius_m"]),
                                             "finish_x_m": float(r["finish_x_m"]),
                                             "region_y_m": (float(r["region_y_min_m"]), float(r["region_y_max_m"]))})
        if r["cone_x_m"] != "":
            c["cones"].append((float(r["cone_x_m"]), float(r["cone_y_m"])))
    return courses


def plot_experiment(d, out):
    runs = read_rows(os.path.join(d, "runs.csv"))
    if not runs:
        sys.stderr.write("satyrr_plot: %s holds no runs.csv\n" % d)
        return []
    courses = read_courses(os.path.join(d, "courses.csv"))
    os.makedirs(out, exist_ok=True)
    written = []
    combos = []
    for r in runs:
        if r["combination"] not in combos:
            combos.append(r["combination"])

    def trace(r):
        return read_csv(os.path.join(d, "runs", "%s-run%s.csv" % (r["combination"], r["run"])))

    def course_of(combo):
        return "straight_line" if combo.endswith("straight") else "three_cone_weave"

    # Paths: one panel per combination, every successful run.
    n = len(combos)
    cols = 2 if n > 1 else 1
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(7 * cols, 2.6 * rows), squeeze=False)
    for i, combo in enumerate(combos):
        ax = axes[i // cols][i % cols]
        course = courses.get(course_of(combo))
        if course:
            draw_course(ax, course)
        for r in runs:
            if r["combination"] != combo:
                continue
            t = trace(r)
            if not t:
                continue
            ok = r["success"] == "1"
            line, = ax.plot(t["x_m"], t["y_m"], linewidth=1, alpha=0.8 if ok else 0.4, color=None if ok else "red")
            ax.plot(t["odo_x_m"], t["odo_y_m"], linewidth=0.8, linestyle=":", color=line.get_color())
        ax.set_title("%s (solid: true, dotted: odometry, red: failed)" % combo, fontsize=9)
    for j in range(n, rows * cols):
        axes[j // cols][j % cols].axis("off")
    save(fig, out, "paths.png", written)

    # Single run(s): the HMI on the cone course, one per mapping.
    picks = []
    for m in ("velocity", "acceleration"):
        for r in runs:
            if r["combination"] == "hmi-%s-cone" % m and r["success"] == "1":
                picks.append(r)
                break
    if not picks:
        picks = [r for r in runs if r["success"] == "1"][:1] or runs[:1]
    fig, axes = plt.subplots(5, 1, figsize=(9, 12), sharex=True)
    for r in picks:
        t = trace(r)
        if not t:
            continue
        tag = "VM" if "velocity" in r["combination"] else "AM"
        ts = t["t_s"]
        axes[0].plot(ts, t["speed_mps"], label="%s actual" % tag)
        axes[0].plot(ts, t["des_speed_mps"], linestyle="--", label="%s desired" % tag)
        axes[1].plot(ts, t["est_x_m"], label="%s x_w actual" % tag)
        axes[1].plot(ts, t["des_x_m"], linestyle="--", label="%s x_w desired" % tag)
        axes[2].plot(ts, [p * 57.2958 for p in t["pitch_rad"]], label="%s pitch" % tag)
        axes[2].plot(ts, [p * 57.2958 for p in t["des_tilt_rad"]], linestyle="--", label="%s tilt desired" % tag)
        axes[3].plot(ts, t["wheel_torque_l_nm"], label="%s wheel L" % tag)
        axes[3].plot(ts, t["wheel_torque_r_nm"], label="%s wheel R" % tag)
        axes[4].plot(ts, t["pilot_cop_x_m"], label="%s pilot CoM (CoP x)" % tag)
        axes[4].plot(ts, t["pilot_lean_m"], linestyle="--", label="%s lean p_x" % tag)
    for ax, yl in zip(axes, ("speed [m/s]", "wheel position [m]", "pitch [deg]", "torque [N m]", "pilot [m]")):
        ax.set_ylabel(yl)
        ax.grid(True)
        ax.legend(fontsize=7, loc="upper left")
    axes[-1].set_xlabel("time from the start of the countdown [s]")
    axes[0].set_title("single run: " + ", ".join("%s run %s" % (r["combination"], r["run"]) for r in picks), fontsize=9)
    save(fig, out, "single_run.png", written)

    # CT per combination with min/max bars.
    fig, ax = plt.subplots(figsize=(max(6, 1.1 * n), 4.5))
    for i, combo in enumerate(combos):
        cts = [float(r["ct_s"]) for r in runs if r["combination"] == combo and r["success"] == "1"]
        failed = sum(1 for r in runs if r["combination"] == combo and r["success"] != "1")
        if cts:
            mean = sum(cts) / len(cts)
            ax.bar(i, mean, color="tab:blue" if combo.endswith("straight") else "tab:green")
            ax.errorbar(i, mean, yerr=[[mean - min(cts)], [max(cts) - mean]], color="k", capsize=5)
            ax.text(i, max(cts) + 0.2, "%.1f s\n%d failed" % (mean, failed), ha="center", fontsize=7)
    top = max([float(r["ct_s"]) for r in runs if r["success"] == "1"] or [1.0])
    ax.set_ylim(0.0, 1.2 * top)
    ax.set_xticks(range(n))
    ax.set_xticklabels(combos, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("completion time [s]")
    ax.set_title("CT per combination: mean, min/max over the successful runs")
    ax.grid(True, axis="y")
    save(fig, out, "ct.png", written)
    return written


if __name__ == "__main__":
    sys.exit(main())
