"""What the Python benchmark harnesses (bench/python/, bench/batch/) share: the machine's load
(the CPU other processes take during a run, which the results report beside every ratio) and
the Markdown table lines and progress of the results files."""

import sys


def log(*a):
    print(*a, file=sys.stderr, flush=True)


def busy_ticks():
    """The whole machine's busy CPU time so far, in clock ticks (/proc/stat)."""
    with open("/proc/stat") as f:
        cpu = f.readline().split()
    return sum(int(cpu[i]) for i in (1, 2, 3, 6, 7, 8))


def process_ticks(pid):
    """A process's user + system CPU time in clock ticks; 0 once it is gone."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return int(fields[11]) + int(fields[12])
    except (OSError, ValueError, IndexError):
        return 0


def loadavg():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def row(*cells):
    print("| " + " | ".join(str(c) for c in cells) + " |")


def rule(columns):
    print("|" + "---|" * columns)
