#!/usr/bin/env python3
"""Side-by-side wake-up latency of pactd's loop and of cyclictest, run one after the other by
`tools/pact bench`, from their outputs:  jitter_report.py CYCLICTEST_OUT PACTD_OUT"""
import re
import sys


def cyclictest_stats(text):
    hist = {}
    for line in text.splitlines():
        m = re.match(r"^(\d{6})\s+(\d+)$", line.strip())
        if m:
            hist[int(m.group(1))] = hist.get(int(m.group(1)), 0) + int(m.group(2))
    overflow = int(re.search(r"# Histogram Overflows: (\d+)", text).group(1))
    mx = int(re.search(r"# Max Latencies: (\d+)", text).group(1))
    total = sum(hist.values()) + overflow

    def pct(q):
        rank, seen = q * (total - 1) + 1, 0
        for us in sorted(hist):
            seen += hist[us]
            if seen >= rank:
                return float(us)
        return float(mx)

    return total, pct(0.5), pct(0.99), float(mx)


def pactd_stats(text):
    def row(name):
        m = re.search(name + r" us:\s+p50 ([\d.]+)\s+p99 ([\d.]+)\s+max ([\d.]+)", text)
        return tuple(float(x) for x in m.groups()) if m else (float("nan"),) * 3

    ticks = re.search(r"^ticks (\d+)", text, re.M)
    over = re.search(r"overruns (\d+), missed periods (\d+)", text)
    return (int(ticks.group(1)) if ticks else 0, row("wake-up latency"), row("compute time"),
            row("controller tick"), over.groups() if over else ("?", "?"))


def main():
    ct_text = open(sys.argv[1]).read()
    pd_text = open(sys.argv[2]).read()
    n, p50, p99, mx = cyclictest_stats(ct_text)
    ticks, wake, compute, control, (overruns, missed) = pactd_stats(pd_text)
    print("| 1 kHz, same machine, one after the other | samples | p50 (us) | p99 (us) | max (us) |")
    print("|---|---|---|---|---|")
    print(f"| cyclictest wake-up latency (the machine's limit) | {n} | {p50:.0f} | {p99:.0f} | {mx:.0f} |")
    print(f"| pactd wake-up latency | {ticks} | {wake[0]:.0f} | {wake[1]:.0f} | {wake[2]:.0f} |")
    print(f"| pactd compute (read, control, write; plant step included) | {ticks} | {compute[0]:.0f} | {compute[1]:.0f} | {compute[2]:.0f} |")
    print(f"| pactd controller tick alone | {ticks} | {control[0]:.0f} | {control[1]:.0f} | {control[2]:.0f} |")
    print(f"\npactd overruns: {overruns}, missed periods: {missed}")


if __name__ == "__main__":
    main()
