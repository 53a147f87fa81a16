"""Runs OctoTrav's benchmarks side by side with plain OctoMap and prints one table.

Each engine ingests the same recorded scans in a process of its own (whole process against
whole process); every ratio comes from figures measured in this run, on this machine.
Called by benchmarks/run after the Release build.
"""
import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time


def run_json(cmd):
    t0 = time.monotonic()
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    wall = time.monotonic() - t0
    line = [l for l in out.splitlines() if l.startswith("{")][-1]
    d = json.loads(line)
    d["process_s"] = wall
    return d


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


class Table:
    def __init__(self):
        self.rows = []

    def add(self, figure, ours, base, ratio, target, met):
        self.rows.append((figure, ours, base, ratio, target, met))

    def show(self):
        head = ("figure", "ours", "baseline", "ratio", "target", "met")
        widths = [max(len(str(r[i])) for r in self.rows + [head]) for i in range(6)]
        fmt = " | ".join("{:<%d}" % w for w in widths)
        print("| " + fmt.format(*head) + " |")
        print("|" + "|".join("-" * (w + 2) for w in widths) + "|")
        for r in self.rows:
            print("| " + fmt.format(*[str(x) for x in r]) + " |")


def yes(b):
    return "yes" if b else "**no**"


def middle(items):
    """The item of the median first element (a ratio) among (ratio, ...) tuples."""
    return sorted(items, key=lambda q: q[0])[len(items) // 2]


def stream_ratio(d):
    return d["streaming_p99_ms"] / d["one_point_p99_ms"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    b = lambda name: os.path.join(a.bin, name)
    table = Table()
    with tempfile.TemporaryDirectory(prefix="octotrav-bench-") as tmp:
        scans = os.path.join(tmp, "two_storey.scans")
        make = [b("octotrav_bench_make_scans"), "two_storey", "--out", scans]
        if a.quick:
            make += ["--max-scans", "60"]
        print(subprocess.run(make, check=True, capture_output=True, text=True).stdout.strip(),
              file=sys.stderr)

        # 1-2. Ingestion and the traversability update, at 0.05 m and 0.1 m, 30 m range.
        for res in ("0.05", "0.1"):
            def ingest(engine):
                cmd = [b("octotrav_bench_ingest"), "--engine", engine.rstrip("+5-"),
                       "--resolution", res, "--max-range", "30", "--scans", scans]
                if engine == "ours-":  # every dependent voxel estimated anew: the folding's baseline
                    cmd += ["--no-fold"]
                if engine == "ours5":  # the update once every 5 scans (2 Hz at 10 Hz scans)
                    cmd += ["--refresh-every", "5"]
                if engine == "ours+":  # the extras in a run of their own, off the clock above
                    cmd += ["--full-recompute", "--io", tmp, "--save",
                            os.path.join(tmp, f"map_{res}.ot")]
                print("running", " ".join(os.path.basename(c) for c in cmd), file=sys.stderr)
                return run_json(cmd)

            # The machine's speed drifts over minutes, and OctoMap's long run with it: OctoMap
            # and ours in turns, three pairs, and the pair of the median ratio (whole process)
            # gives the figures compared with OctoMap.
            pairs = []
            for _ in range(1 if a.quick else 3):
                m_i = ingest("octomap")
                o_i = ingest("ours")
                pairs.append((m_i["process_s"] / o_i["process_s"], m_i, o_i))
            _, m, o = middle(pairs)
            r = {engine: ingest(engine) for engine in ("ours5", "exact", "ours+", "ours-")}
            e, x = r["exact"], r["ours+"]
            pair_note = f", median of {len(pairs)} pairs" if len(pairs) > 1 else ""
            ratio = o["points_per_s"] / m["points_per_s"]
            table.add(f"ingestion {res} m, points/s ({o['scans']} scans, {o['points']} points"
                      f"{pair_note})",
                      f"{o['points_per_s']:.0f}", f"{m['points_per_s']:.0f}", f"{ratio:.2f}x",
                      ">= 4x", yes(ratio >= 4))
            pr = m["process_s"] / o["process_s"]
            table.add(f"ingestion {res} m, whole process [s]", f"{o['process_s']:.1f}",
                      f"{m['process_s']:.1f}", f"{pr:.2f}x", ">= 4x", yes(pr >= 4))
            if len(pairs) > 1:
                table.add(f"ingestion {res} m, whole process, each pair in turn [s]",
                          " / ".join(f"{q[2]['process_s']:.1f}" for q in pairs),
                          " / ".join(f"{q[1]['process_s']:.1f}" for q in pairs),
                          " / ".join(f"{q[0]:.2f}x" for q in pairs), "-", "-")
            table.add(f"per-scan time {res} m, p95 [ms]", f"{o['scan_ms_p95']:.0f}",
                      f"{m['scan_ms_p95']:.0f}", f"{m['scan_ms_p95'] / o['scan_ms_p95']:.2f}x",
                      "<= 100 ms" if res == "0.05" else "-",
                      yes(o["scan_ms_p95"] <= 100) if res == "0.05" else "-")
            o5 = r["ours5"]
            r5 = o5["points_per_s"] / m["points_per_s"]
            table.add(f"ingestion {res} m, update every 5 scans, points/s", f"{o5['points_per_s']:.0f}",
                      f"{m['points_per_s']:.0f}", f"{r5:.2f}x", ">= 4x", yes(r5 >= 4))
            pr5 = m["process_s"] / o5["process_s"]
            table.add(f"ingestion {res} m, update every 5 scans, whole process [s]",
                      f"{o5['process_s']:.1f}", f"{m['process_s']:.1f}", f"{pr5:.2f}x", ">= 4x",
                      yes(pr5 >= 4))
            table.add(f"per-scan time {res} m, update every 5 scans, p95 [ms]",
                      f"{o5['scan_ms_p95']:.0f}", f"{m['scan_ms_p95']:.0f}",
                      f"{m['scan_ms_p95'] / o5['scan_ms_p95']:.2f}x", "-", "-")
            table.add(f"traversability update {res} m, update every 5 scans, share",
                      f"{100 * o5['trav_share']:.0f}%", "-", "-", "<= 20%", yes(o5["trav_share"] <= 0.2))
            table.add(f"exact per-ray insertion {res} m, points/s", f"{e['points_per_s']:.0f}",
                      f"{m['points_per_s']:.0f}", f"{e['points_per_s'] / m['points_per_s']:.2f}x",
                      "(reference)", "-")
            table.add(f"traversability update {res} m, share of a scan", f"{100 * o['trav_share']:.0f}%",
                      "-", "-", "<= 20%", yes(o["trav_share"] <= 0.2))
            other = o["recomputed_per_scan"] - o["recomputed_footprint_per_scan"] - \
                o["recomputed_grown_per_scan"]
            table.add(f"traversability update {res} m, voxels recomputed per scan: surface at the "
                      f"footprint / grown support / not surface ({o['changed_per_scan']:.0f} changed)",
                      f"{o['recomputed_footprint_per_scan']:.0f} / "
                      f"{o['recomputed_grown_per_scan']:.0f} / {other:.0f}", "-", "-", "-", "-")
            nf = r["ours-"]
            folded_foot = o["folded_per_scan"] - o["folded_grown_per_scan"]
            table.add(f"traversability update {res} m, estimates folded into kept sums per scan: "
                      f"at the footprint / grown support (kept: "
                      f"{o['footprints_kept_bytes_max'] / 1e6:.0f} MB)",
                      f"{folded_foot:.0f} of {o['recomputed_footprint_per_scan']:.0f} / "
                      f"{o['folded_grown_per_scan']:.0f} of {o['recomputed_grown_per_scan']:.0f}",
                      "-", "-", "-", "-")
            table.add(f"traversability update {res} m, per scan p50, folding vs estimating anew "
                      f"[ms] (whole process {o['process_s']:.1f} vs {nf['process_s']:.1f} s)",
                      f"{o['trav_ms_p50']:.1f}", f"{nf['trav_ms_p50']:.1f}",
                      f"{nf['trav_ms_p50'] / max(o['trav_ms_p50'], 1e-9):.2f}x", "-", "-")
            full_ms = 1e3 * x["full_recompute_s"]
            table.add(f"traversability update {res} m, per scan vs full recomputation [ms]",
                      f"{o['trav_ms_p50']:.1f}", f"{full_ms:.0f}",
                      f"{full_ms / max(o['trav_ms_p50'], 1e-9):.1f}x", "-", "-")
            mr = o["memory_bytes"] / m["memory_bytes"]
            table.add(f"tree memory {res} m [MB] (peak RSS {o['peak_rss_bytes'] / 1e6:.0f} vs "
                      f"{m['peak_rss_bytes'] / 1e6:.0f} MB)", f"{o['memory_bytes'] / 1e6:.1f}",
                      f"{m['memory_bytes'] / 1e6:.1f}", f"{mr:.2f}x", "<= 1.6x", yes(mr <= 1.6))
            table.add(f".ot write / read {res} m [MB/s] ({x['file_bytes'] / 1e6:.1f} MB)",
                      f"{x['write_mb_s']:.0f} / {x['read_mb_s']:.0f}", "-", "-", ">= 100",
                      yes(min(x["write_mb_s"], x["read_mb_s"]) >= 100))

        # 3. Flat cost over a long run of the large site.
        flat = [b("octotrav_bench_ingest"), "--engine", "ours", "--scene", "large_site",
                "--speed", "0.5"]
        if a.quick:
            flat += ["--max-scans", "400"]
        print("running the long large-site run", file=sys.stderr)
        f = run_json(flat)
        fr = f["tenth10_median_ms"] / f["tenth2_median_ms"]
        table.add(f"flat cost, large site ({f['scans']} scans, {f['resolution']} m): median scan "
                  "of the last tenth / second tenth [ms]", f"{f['tenth10_median_ms']:.0f}",
                  f"{f['tenth2_median_ms']:.0f}", f"{fr:.2f}", "<= 1.20", yes(fr <= 1.2))

        # 5-6. Files and in-process queries on a 50 x 50 m site at 0.05 m.
        # With the 0.1 m map the DDS section serves: its 10,000-point batch answered in process.
        kcmd = [b("octotrav_bench_kernels"), "--site-m", "20" if a.quick else "50",
                "--map", os.path.join(tmp, "map_0.1.ot"), "--x0", "-10", "--y0", "-10",
                "--size", "20", "--benchmark_format=json", "--benchmark_min_time=0.2",
                # The median of five: a single 0.2 s window of these memory-bound loops moved
                # between 0.9 and 2.6 ms with the machine's other load.
                "--benchmark_repetitions=5", "--benchmark_report_aggregates_only=true"]
        k = json.loads(subprocess.run(kcmd, check=True, capture_output=True, text=True).stdout)
        bm = {x["name"].removesuffix("_median"): x for x in k["benchmarks"]
              if x.get("aggregate_name", "median") == "median"}
        site = "20 x 20" if a.quick else "50 x 50"
        q = bm["BM_PointQueries10k/real_time"]
        table.add("10,000 point queries in process [ms]", f"{q['real_time']:.2f}", "-", "-",
                  "< 2 ms", yes(q["real_time"] < 2))
        qb = bm["BM_PointQueries10kBatch/real_time"]
        table.add("10,000 point queries in process, one batch [ms]", f"{qb['real_time']:.2f}", "-",
                  "-", "< 2 ms", yes(qb["real_time"] < 2))
        w, rd, ld = bm["BM_OtWrite/real_time"], bm["BM_OtRead/real_time"], bm["BM_MapLoad/real_time"]
        table.add(f".ot write / read, {site} m site at 0.05 m [MB/s] ({w['bytes'] / 1e6:.0f} MB)",
                  f"{w['MB_per_s']:.0f} / {rd['MB_per_s']:.0f}", "-", "-", ">= 100",
                  yes(min(w["MB_per_s"], rd["MB_per_s"]) >= 100))
        table.add(f"load of the {site} m map at 0.05 m [s]", f"{ld['real_time'] / 1e3:.2f}", "-", "-",
                  "< 2 s", yes(ld["real_time"] < 2000))

        # 6. Over DDS on loopback: the real server on the 0.1 m map, ddsperf beside it.
        dds = b("octotrav_bench_dds")
        server = b("octotrav-server")
        if not (os.path.exists(dds) and os.path.exists(server)):
            table.add("queries over DDS", "not built", "-", "-", "-", "-")
        else:
            env = dict(os.environ)
            cfg = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                               "config", "cyclonedds-loopback.xml")
            env["CYCLONEDDS_URI"] = "file://" + cfg
            print("running the DDS queries and ddsperf", file=sys.stderr)

            def ours(extra=()):
                srv = subprocess.Popen([server, "--map", os.path.join(tmp, "map_0.1.ot"),
                                        "--save-to", os.path.join(tmp, "served.ot"), "--domain",
                                        "230", *extra], env=env, stdout=subprocess.DEVNULL,
                                       stderr=subprocess.DEVNULL)
                try:
                    return json.loads(subprocess.run(
                        [dds, "--domain", "230", "--scans", scans, "--x0", "-10", "--y0", "-10",
                         "--size", "20"], env=env, check=True, capture_output=True,
                        text=True).stdout.strip().splitlines()[-1])
                finally:
                    srv.send_signal(2)
                    srv.wait(timeout=60)

            def ddsperf_rtt_ms():
                pong = subprocess.Popen(["ddsperf", "-D", "6", "-i", "231", "pong"], env=env,
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                ping = subprocess.run(["ddsperf", "-D", "5", "-i", "231", "ping"], env=env,
                                      capture_output=True, text=True).stdout
                pong.wait(timeout=30)
                half = [float(l.split(" 50% ")[1].split("us")[0]) for l in ping.splitlines()
                        if " 50% " in l]
                # ddsperf prints half the round trip: doubled, like with like.
                return 2 * sorted(half)[len(half) // 2] / 1e3 if half else float("nan")

            # The machine's speed drifts over minutes: ours and ddsperf are measured in turns, and
            # the round trip's ratio is the median of the rounds' ratios (each round's two
            # figures taken a few seconds apart); the other figures are the middle round's.
            rounds = []
            for _ in range(1 if a.quick else 3):
                d_i = ours()
                rounds.append((d_i["one_point_p50_ms"] / ddsperf_rtt_ms(), d_i))
            r1, d = middle(rounds)
            rtt_ms = d["one_point_p50_ms"] / r1
            table.add("one-point query round trip over DDS, p50 [ms]"
                      + (f" (median of {len(rounds)} rounds)" if len(rounds) > 1 else ""),
                      f"{d['one_point_p50_ms']:.3f}", f"{rtt_ms:.3f} (ddsperf)", f"{r1:.1f}x",
                      "<= 3x", yes(r1 <= 3))
            # The same points 30 times on an unchanged map: from the second call on, the server
            # answers the predictions from what it kept.
            table.add("10,000-point query over DDS, p50 [ms] (the same points 30 times)",
                      f"{d['query_10k_p50_ms']:.1f}", "-", "-", "< 10 ms",
                      yes(d["query_10k_p50_ms"] < 10))
            table.add("10,000-point query over DDS, the first call / 10,000 other points at each "
                      "call, p50 of 5 [ms]",
                      f"{d['query_10k_first_ms']:.1f} / {d['query_10k_fresh_p50_ms']:.1f}", "-",
                      "-", "-", "-")
            # A planner's lattice asked each cycle while the map changes: what a scan changes
            # near the points is predicted anew.
            table.add("the same 10,000 points every 50 ms while scans stream in at 10 Hz, p50 of "
                      "20 [ms]", f"{d['query_10k_streaming_p50_ms']:.1f}", "-", "-", "-", "-")
            mq = bm.get("BM_MapQueries10kBatch/real_time")
            if mq:
                table.add(f"the same 10,000 points in process, one batch, every prediction made "
                          f"[ms] ({mq['inferred']:.0f} predicted of {mq['found']:.0f} answered)",
                          f"{mq['real_time']:.1f}", "-", "-", "-", "-")
            mr = bm.get("BM_MapQueries10kBatchRepeated/real_time")
            if mr:
                table.add("the same batch asked again, the predictions kept [ms]",
                          f"{mr['real_time']:.2f}", "-", "-", "-", "-")
            table.add("one-point queries per second, 4 clients at once", f"{d['clients4_qps']:.0f}",
                      "-", "-", ">= 5000", yes(d["clients4_qps"] >= 5000))
            # Each p99 spans 5 s of queries (about 50 scans); the machine's load still moves one
            # round's: the median of the rounds' ratios.
            r2, d2 = middle([(stream_ratio(x), x) for _, x in rounds])
            table.add("one-point query p99 while scans stream at 10 Hz vs idle [ms]"
                      + (f" (median of {len(rounds)} rounds)" if len(rounds) > 1 else ""),
                      f"{d2['streaming_p99_ms']:.2f}", f"{d2['one_point_p99_ms']:.2f}",
                      f"{r2:.1f}x", "<= 2x", yes(r2 <= 2))
            # The server's default (--threads auto) takes one thread for the scans while one keeps
            # up; the same with both cores on every scan, for comparison.
            r3, d3 = middle([(stream_ratio(x), x)
                             for x in (ours(["--threads", "2"]) for _ in range(1 if a.quick else 3))])
            table.add("the same, server --threads 2 (both cores to every scan) [ms]",
                      f"{d3['streaming_p99_ms']:.2f}", f"{d3['one_point_p99_ms']:.2f}",
                      f"{r3:.1f}x", "-", "-")

        # Scenario scores, fast insertion against exact per-ray casting.
        sc = b("octotrav_bench_scenarios")
        if os.path.exists(sc):
            print("running the scenario suite with both insertions", file=sys.stderr)
            s = run_json([sc])
            table.add("scenario suite, largest |F1 fast - F1 exact| [pp] (" + s["worst_f1_scene"] + ")",
                      f"{s['max_df1_pp']:.2f}", "-", "-", "<= 0.5", yes(s["max_df1_pp"] <= 0.5))
            table.add("scenario suite, largest |unsafe fast - unsafe exact| [pp]",
                      f"{s['max_dunsafe_pp']:.2f}", "-", "-", "<= 0.5", yes(s["max_dunsafe_pp"] <= 0.5))

    print(f"OctoTrav benchmarks, {time.strftime('%Y-%m-%d')}, commit "
          f"{subprocess.run(['git', 'rev-parse', '--short', 'HEAD'], capture_output=True, text=True, cwd=os.path.dirname(__file__)).stdout.strip()}, "
          f"{cpu_name()}, {os.cpu_count()} cores" + (" (--quick)" if a.quick else ""))
    print()
    table.show()


if __name__ == "__main__":
    main()
