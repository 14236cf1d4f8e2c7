"""Runs a command REPEAT times through /usr/bin/time, its output to OUT, and prints
"wall_median cpu_median peak_rss_kib" (the peak RSS is the command's own, not that of a fork of
python). Used by cli_vs_scipy.sh and cli_estimation.sh:

    python3 benches/measure.py REPEAT OUT COMMAND [ARGS...]
"""
import statistics, subprocess, sys, time
repeat, out, cmd = int(sys.argv[1]), sys.argv[2], sys.argv[3:]
walls, cpus, peak = [], [], 0
stats = out + ".time"
for _ in range(repeat):
    with open(out, "wb") as f:
        t0 = time.perf_counter()
        subprocess.run(["/usr/bin/time", "-f", "%U %S %M", "-o", stats] + cmd, stdout=f, check=True)
        walls.append(time.perf_counter() - t0)
    u, s, m = open(stats).read().split()[-3:]
    cpus.append(float(u) + float(s))
    peak = max(peak, int(m))
print(statistics.median(walls), statistics.median(cpus), peak)
