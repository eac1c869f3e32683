"""A single-node Slurm cluster started by hand, as the caller's own processes.

SlurmCluster(tmp_dir) makes a MUNGE key, starts munged on a socket of its own, writes a
slurm.conf for this host on 127.0.0.1 with free ports and every state, spool, pid and log file
inside tmp_dir, starts slurmctld and slurmd in the foreground (-D) as child processes, and waits
until the node is idle. Leaving the `with` block (normally or by an exception) stops the three
daemons by their PIDs and waits for them, and kills any job step daemon (slurmstepd) still
running under tmp_dir's spool folder, so that nothing outlives the cluster.

Nothing outside tmp_dir is read or written by the daemons: not /etc/slurm, /etc/munge,
/run/munge or /var/spool/slurm. Client commands (sbatch, sinfo, squeue, scontrol) must get
`env()`, whose SLURM_CONF names the temporary slurm.conf; cluster.run() does that.

Run as a script, it starts a cluster, measures the time to the first job and the rate at which
Slurm starts the tasks of an array job, and stops the cluster:

    /usr/bin/python3 tests/cluster/slurm_cluster.py [--tasks 16] [--cpus 2]
"""

import argparse
import os
import pwd
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# The daemons Debian's slurm-wlm, slurm-client and munge install. A machine without them skips
# the Slurm tests (missing_binaries() names what is missing); every other failure is an error.
DAEMONS = ("munged", "slurmctld", "slurmd")
CLIENTS = ("sbatch", "scancel", "sinfo", "squeue", "scontrol")
SBIN = (Path("/usr/sbin"), Path("/usr/bin"))

# Bounds on waits that normally end within a second or two; reaching one is a failure that says
# which daemon did not come up (with the end of its log), never a reason to go on.
START_TIMEOUT_S = 20.0
STOP_TIMEOUT_S = 10.0


def find_binary(name):
    """The path of a Slurm or MUNGE program: PATH first, then /usr/sbin (not on every PATH)."""
    found = shutil.which(name)
    if found:
        return found
    for folder in SBIN:
        if (folder / name).is_file() and os.access(folder / name, os.X_OK):
            return str(folder / name)
    return None


def missing_binaries():
    """The names of the daemons and clients this machine lacks (empty when all are there)."""
    return [name for name in DAEMONS + CLIENTS if find_binary(name) is None]


def free_port():
    """A TCP port on 127.0.0.1 that nothing listens on now. The daemons bind it moments later;
    another process could take it in between, which start() reports as that daemon failing."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def short_hostname():
    """The name slurmctld and slurmd compare SlurmctldHost and NodeName with (up to the first
    dot, as Slurm's gethostname_short does)."""
    return socket.gethostname().split(".")[0]


def real_memory_mb():
    """MemTotal in MiB, the RealMemory slurmd itself reports (`slurmd -C`)."""
    with open("/proc/meminfo", encoding="ascii") as meminfo:
        for line in meminfo:
            if line.startswith("MemTotal:"):
                return int(line.split()[1]) // 1024
    raise RuntimeError("no MemTotal in /proc/meminfo")


class SlurmError(RuntimeError):
    """A daemon did not start, stop or answer; the message carries the end of its log."""


class SlurmCluster:
    """munged + slurmctld + slurmd on this host, all state under `root` (which must exist and be
    empty or new). Use as a context manager; `start()`/`stop()` for finer control."""

    def __init__(self, root, cpus=2, node_name=None, scheduler_parameters="batch_sched_delay=0"):
        self.root = Path(root).resolve()
        self.cpus = cpus
        self.scheduler_parameters = scheduler_parameters
        self.node_name = node_name or short_hostname()
        self.munge_socket = self.root / "munge" / "munge.socket"
        self.conf = self.root / "slurm.conf"
        self.spool = self.root / "slurmd"
        self.state = self.root / "slurmctld"
        self.log_dir = self.root / "log"
        self.processes = {}  # daemon name -> Popen, in start order
        self.killed = []  # PIDs of job processes stop() found still running after the daemons
        self.start_s = None  # seconds from start() until the node was idle

    # -- configuration -----------------------------------------------------------------------

    def env(self, extra=None):
        """The environment for client commands and job scripts: SLURM_CONF is the cluster's."""
        # Slurm's variables of the caller (a user's SBATCH_PARTITION, or those of a job the
        # tests run inside) would change or misdirect this cluster's jobs.
        prefixes = ("SLURM_", "SBATCH_", "SALLOC_", "SRUN_", "SQUEUE_", "SINFO_", "SCONTROL_")
        env = {k: v for k, v in os.environ.items() if not k.startswith(prefixes)}
        env["SLURM_CONF"] = str(self.conf)
        env.update(extra or {})
        return env

    def _write_munge_key(self):
        munge_dir = self.munge_socket.parent
        munge_dir.mkdir(mode=0o700, parents=True)
        key = munge_dir / "munge.key"
        # munged refuses a key readable by others; 1024 random bytes, as mungekey makes.
        fd = os.open(key, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o400)
        try:
            os.write(fd, os.urandom(1024))
        finally:
            os.close(fd)
        return key

    def _write_slurm_conf(self):
        user = _user_name()
        for folder in (self.spool, self.state, self.log_dir):
            folder.mkdir(mode=0o755, parents=True)
        plugstack = self.root / "plugstack.conf"
        # No SPANK plugins: the system's /etc/slurm/plugstack.conf is not read.
        plugstack.write_text("")
        settings = [
            ("ClusterName", "shadelabtest"),
            ("SlurmctldHost", f"{self.node_name}(127.0.0.1)"),
            ("SlurmctldPort", free_port()),
            ("SlurmdPort", free_port()),
            # The daemons run as the current user (root on the CI machines), and jobs as the user
            # who submits them.
            ("SlurmUser", user),
            ("SlurmdUser", user),
            ("AuthType", "auth/munge"),
            ("AuthInfo", f"socket={self.munge_socket}"),
            ("CredType", "cred/munge"),
            ("StateSaveLocation", self.state),
            ("SlurmdSpoolDir", self.spool),
            ("SlurmctldPidFile", self.root / "slurmctld.pid"),
            ("SlurmdPidFile", self.root / "slurmd.pid"),
            ("SlurmctldLogFile", self.log_dir / "slurmctld.log"),
            ("SlurmdLogFile", self.log_dir / "slurmd.log"),
            ("SlurmctldDebug", "info"),
            ("SlurmdDebug", "info"),
            ("PlugStackConfig", plugstack),
            ("MailProg", "/bin/true"),
            # No cgroups, no accounting: nothing the test does not start itself.
            ("ProctrackType", "proctrack/linuxproc"),
            ("TaskPlugin", "task/none"),
            ("JobAcctGatherType", "jobacct_gather/none"),
            ("AccountingStorageType", "accounting_storage/none"),
            ("JobCompType", "jobcomp/none"),
            ("MpiDefault", "none"),
            ("SwitchType", "switch/none"),
            ("SchedulerType", "sched/backfill"),
            # Jobs are scheduled as soon as they are submitted or CPUs free up, rather than in
            # a pass up to 3 s later (batch_sched_delay's default): a shorter test, the same
            # scheduling otherwise.
            ("SchedulerParameters", self.scheduler_parameters),
            ("SelectType", "select/cons_tres"),
            ("SelectTypeParameters", "CR_Core"),
            # The node as configured here even on a machine with more cores, and never drained
            # for having fewer than configured.
            ("SlurmdParameters", "config_overrides"),
            ("ReturnToService", 2),
            # Short timeouts: a test cluster that stalls should fail fast.
            ("SlurmctldTimeout", 10),
            ("SlurmdTimeout", 10),
            ("MessageTimeout", 5),
            ("InactiveLimit", 0),
            ("KillWait", 2),
            ("Waittime", 0),
            # A finished job's record is kept 4 s, longer than `sbatch --wait` polls (2 s), so it
            # always finds its job's exit status (a purged job would read as success); and with
            # no more than 4, sbatch keeps polling every 2 s rather than backing off to 8 and 32 s
            # (sbatch.c's _job_wait grows its interval only while it is below MinJobAge / 2).
            ("MinJobAge", 4),
        ]
        lines = ["# Written by tests/cluster/slurm_cluster.py for one test run."]
        lines += [f"{key}={value}" for key, value in settings if value != ""]
        lines.append(
            f"NodeName={self.node_name} NodeAddr=127.0.0.1 CPUs={self.cpus} "
            f"RealMemory={real_memory_mb()} State=UNKNOWN"
        )
        lines.append(
            f"PartitionName=debug Nodes={self.node_name} Default=YES MaxTime=INFINITE State=UP"
        )
        self.conf.write_text("\n".join(lines) + "\n")

    # -- processes ---------------------------------------------------------------------------

    def _spawn(self, name, args):
        log = open(self.log_dir / f"{name}.stderr", "wb")
        try:
            # Its own session, so that a terminal's Ctrl-C reaches the test, which stops the
            # daemons in order, rather than reaching every daemon at once.
            process = subprocess.Popen(
                [find_binary(name), *map(str, args)],
                stdin=subprocess.DEVNULL,
                stdout=log,
                stderr=subprocess.STDOUT,
                env=self.env(),
                start_new_session=True,
            )
        finally:
            log.close()
        self.processes[name] = process
        return process

    def log_tail(self, name, lines=15):
        """The last lines of a daemon's log file and its standard error, for error messages."""
        text = []
        for path in (self.log_dir / f"{name}.log", self.log_dir / f"{name}.stderr"):
            if path.exists():
                tail = path.read_text(errors="replace").splitlines()[-lines:]
                text.append(f"--- {path.name}\n" + "\n".join(tail))
        return "\n".join(text) or f"(no log of {name})"

    def _check_alive(self, name):
        process = self.processes[name]
        if process.poll() is not None:
            raise SlurmError(
                f"{name} exited with status {process.returncode} while starting\n"
                + self.log_tail(name)
            )

    def _wait_until(self, what, ready, daemons):
        deadline = time.monotonic() + START_TIMEOUT_S
        delay = 0.01
        while not ready():
            for name in daemons:
                self._check_alive(name)
            if time.monotonic() > deadline:
                raise SlurmError(
                    f"{what} not ready after {START_TIMEOUT_S:.0f} s\n"
                    + "\n".join(self.log_tail(name) for name in daemons)
                )
            time.sleep(delay)
            delay = min(delay * 2, 0.2)

    def run(self, *args, check=True, timeout=60, **kwargs):
        """Runs a Slurm client command against this cluster; returns the CompletedProcess."""
        command = [find_binary(args[0]) or args[0], *map(str, args[1:])]
        result = subprocess.run(
            command,
            env=kwargs.pop("env", self.env()),
            capture_output=True,
            text=True,
            timeout=timeout,
            check=False,
            **kwargs,
        )
        if check and result.returncode != 0:
            raise SlurmError(
                f"{' '.join(command)} exited with status {result.returncode}:\n"
                f"{result.stdout}{result.stderr}"
            )
        return result

    def node_state(self):
        """The node's state as sinfo prints it ("idle", "down*", "unk*" ...), or None while
        slurmctld does not answer yet."""
        result = self.run("sinfo", "--noheader", "--Node", "--format=%t", check=False, timeout=10)
        if result.returncode != 0:
            return None
        return result.stdout.strip() or None

    def start(self):
        started = time.monotonic()
        # sun_path holds 107 bytes; slurmd's own sockets in the spool folder are longer still.
        if len(str(self.spool)) > 80:
            raise SlurmError(f"folder {self.root} too deep for Unix sockets: use a shorter one")
        self.root.mkdir(parents=True, exist_ok=True)
        key = self._write_munge_key()
        self._write_slurm_conf()

        self._spawn(
            "munged",
            [
                "--foreground",
                f"--socket={self.munge_socket}",
                f"--key-file={key}",
                f"--pid-file={self.munge_socket.parent / 'munged.pid'}",
                f"--log-file={self.log_dir / 'munged.log'}",
                f"--seed-file={self.munge_socket.parent / 'munged.seed'}",
                # The key and socket folders are the test's own; --force lets munged run even
                # where a parent folder (such as /tmp) is writable by others.
                "--force",
            ],
        )
        self._wait_until("munged's socket", self.munge_socket.exists, ["munged"])

        # -i: ignore any saved state (there is none: StateSaveLocation is new).
        self._spawn("slurmctld", ["-D", "-i", "-f", self.conf])
        self._spawn("slurmd", ["-D", "-N", self.node_name, "-f", self.conf])
        self._wait_until(
            f"node {self.node_name} idle",
            lambda: self.node_state() == "idle",
            ["munged", "slurmctld", "slurmd"],
        )
        self.start_s = time.monotonic() - started
        return self

    def processes_left(self):
        """PIDs of every process of this cluster other than the daemons and their helpers
        (slurmctld's slurmscriptd): job step daemons (slurmstepd) and whatever the jobs
        started. slurmd starts each slurmstepd detached (its parent is init), so they are found
        by the environment every one of them inherits, whose SLURM_CONF names this cluster's
        own slurm.conf, not by parentage."""
        daemons = {p.pid for p in self.processes.values()}
        marker = f"SLURM_CONF={self.conf}".encode()
        found = []
        for entry in Path("/proc").iterdir():
            if not entry.name.isdigit() or int(entry.name) in daemons:
                continue
            try:
                environ = (entry / "environ").read_bytes().split(b"\0")
                state, parent = _state(int(entry.name))
            except OSError:
                continue  # gone meanwhile, or not ours to read
            if marker in environ and state != "Z" and parent not in daemons:
                found.append(int(entry.name))
        return found

    def stop(self):
        """Cancels every job, waits (bounded) for their processes to end, then stops the daemons
        in reverse start order by their PIDs (SIGTERM, SIGKILL after STOP_TIMEOUT_S) and waits
        for each. A job process still there at the end is killed by its PID. Idempotent."""
        # slurmd leaves running jobs alone when it stops (they survive its restart by design):
        # cancel them through slurmctld first, while it runs.
        if "slurmctld" in self.pids():
            self.run("scancel", f"--user={_user_name()}", check=False, timeout=STOP_TIMEOUT_S)
            deadline = time.monotonic() + STOP_TIMEOUT_S
            delay = 0.01
            while self.processes_left() and time.monotonic() < deadline:
                time.sleep(delay)
                delay = min(delay * 2, 0.2)
        for name in reversed(list(self.processes)):
            process = self.processes[name]
            if process.poll() is None:
                process.send_signal(signal.SIGTERM)
                try:
                    process.wait(timeout=STOP_TIMEOUT_S)
                except subprocess.TimeoutExpired:
                    process.kill()
                    process.wait()
        for pid in self.processes_left():
            try:
                os.kill(pid, signal.SIGKILL)
                self.killed.append(pid)
            except ProcessLookupError:
                pass
        self.processes.clear()

    def pids(self):
        """PIDs of the running daemons, by name."""
        return {name: p.pid for name, p in self.processes.items() if p.poll() is None}

    def __enter__(self):
        try:
            return self.start()
        except BaseException:
            self.stop()
            raise

    def __exit__(self, *exc):
        self.stop()
        return False


def _user_name():
    return pwd.getpwuid(os.getuid()).pw_name


def _state(pid):
    """A process's state letter ("R", "S", "Z" ...) and parent PID, from /proc/PID/stat."""
    stat = Path(f"/proc/{pid}/stat").read_text()
    # The command name, field 2, is in parentheses and may contain spaces.
    fields = stat[stat.rindex(")") + 2 :].split()
    return fields[0], int(fields[1])


# -- measurements (run as a script) ---------------------------------------------------------


def _measure(tasks, cpus, scheduler_parameters):
    with tempfile.TemporaryDirectory(prefix="shadelab-slurm-") as tmp:
        tmp = Path(tmp)
        out = tmp / "out"
        out.mkdir()
        # Each task records when it started and does nothing else.
        script = tmp / "stamp.sh"
        script.write_text(f'#!/bin/sh\ndate +%s.%N > {out}/"${{SLURM_ARRAY_TASK_ID:-0}}".start\n')

        def starts():
            return sorted(float(p.read_text()) for p in out.glob("*.start"))

        begun = time.time()
        cluster = SlurmCluster(
            tmp / "cluster", cpus=cpus, scheduler_parameters=scheduler_parameters
        )
        with cluster:
            print(f"cluster up (node idle) in {cluster.start_s:.2f} s")
            submitted = time.time()
            cluster.run("sbatch", "--wait", "--quiet", f"--output={out}/%j.log", script)
            waited = time.time() - submitted
            first = starts()[0]
            print(
                f"first job: started {first - submitted:.2f} s after sbatch, "
                f"{first - begun:.2f} s after the cluster's start; "
                f"sbatch --wait returned after {waited:.2f} s"
            )
            for path in out.glob("*"):
                path.unlink()

            submitted = time.time()
            cluster.run(
                "sbatch", "--wait", "--quiet", f"--array=0-{tasks - 1}",
                f"--output={out}/%a.log", script,
            )
            waited = time.time() - submitted
            times = starts()
            assert len(times) == tasks, times
            span = times[-1] - times[0]
            rate = f"{(tasks - 1) / span:.1f} tasks/s" if span > 0 else "all at once"
            print(
                f"array of {tasks} on {cpus} CPUs: first task {times[0] - submitted:.2f} s "
                f"after sbatch, last {times[-1] - submitted:.2f} s ({rate}); "
                f"sbatch --wait returned after {waited:.2f} s"
            )
            stopping = time.time()
        print(f"stopped in {time.time() - stopping:.2f} s")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tasks", type=int, default=16, help="array tasks [16]")
    parser.add_argument("--cpus", type=int, default=2, help="CPUs of the node, one a task [2]")
    parser.add_argument(
        "--scheduler-parameters",
        default="batch_sched_delay=0",
        help="slurm.conf's SchedulerParameters ['batch_sched_delay=0'; '' for Slurm's defaults]",
    )
    args = parser.parse_args()
    missing = missing_binaries()
    if missing:
        sys.exit(f"missing Slurm/MUNGE programs: {', '.join(missing)}")
    _measure(args.tasks, args.cpus, args.scheduler_parameters)


if __name__ == "__main__":
    main()
