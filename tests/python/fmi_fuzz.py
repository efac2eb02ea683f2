"""Seeded random FMI 2.0 call sequences against a Co-Simulation FMU, through fmpy's raw bindings.

Each sequence instantiates the FMU and makes a random mix of calls: mostly a master's usual order
(set parameters and inputs, initialize, step, read outputs) with every variable, value and call
perturbed: parameters set in every mode, calls out of order, NaN, infinite, huge, tiny and
out-of-range values, unknown value references, NaN/inf/negative/huge step sizes, wrong
communication points, reset, terminate, FMU states (taken, restored, serialized, deserialized
from good and damaged bytes), status queries, debug logging. The sequences of one seed are
always the same.

Batches of sequences run in child processes, so a crash is counted (and the run goes on with
the next sequence), and each call has a time limit, so a hang is counted too. Reported per FMU:
sequences, crashes, hangs, non-finite outputs after an accepted step, sequences that reached an
accepted step, calls and refusals.

    python tests/python/fmi_fuzz.py target/fmu/OncillaPlant.fmu target/fmu/CpgFeedbackController.fmu \
        --sequences 10000 --seed 1

Exit status 1 when an FMU crashed, hung, gave a non-finite output after an accepted step, or
fewer than half of its sequences reached an accepted step.
"""

import argparse
import ctypes
import json
import math
import os
import random
import select
import subprocess
import sys
import time
from ctypes import POINTER, byref, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p

OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4
EXTREME_REALS = [
    float("nan"), float("inf"), -float("inf"), 1e308, -1e308, 1e6, -1e6, 1e-300, -1e-300,
    0.0, 5e-324, 1.7976931348623157e308,
]
EXTREME_INTS = [0, 1, -1, 2, 3, 5, 7, 1000, -1000, 2**31 - 1, -(2**31), 12345678]
EXTREME_STEPS = [0.0, -0.006, float("nan"), float("inf"), -float("inf"), 1e-300, 5e-324,
                 1e6, 1e3, 100.0, 10.0, 1e308]


def describe(fmu_path):
    """The FMU's variables as dicts, and what fmpy needs to load it."""
    from fmpy import read_model_description

    md = read_model_description(fmu_path)
    variables = []
    for v in md.modelVariables:
        def num(x):
            return None if x is None else float(x)
        variables.append({
            "name": v.name, "vr": v.valueReference, "type": v.type, "causality": v.causality,
            "min": num(v.min) if v.type != "Boolean" else None,
            "max": num(v.max) if v.type != "Boolean" else None,
            "start": v.start,
        })
    return md, variables


class Child:
    """The FMU loaded in this (child) process, and the sequence generator."""

    def __init__(self, fmu_path, report):
        from fmpy import extract
        from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE,
                               fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                               fmi2CallbackLoggerTYPE)
        from fmpy import calloc, free

        self.md, self.vars = describe(fmu_path)
        self.report = report
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=extract(fmu_path),
                               modelIdentifier=self.md.coSimulation.modelIdentifier,
                               instanceName="fuzz")
        self.f = self.slave._functions
        self.messages = 0

        def logger(env, name, status, category, message):
            self.messages += 1

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(logger)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self.resources = ("file://" + os.path.join(self.slave.unzipDirectory, "resources")).encode()
        self.by_type = {t: [v for v in self.vars if v["type"] == t]
                        for t in ("Real", "Integer", "Boolean")}
        self.outputs = [v["vr"] for v in self.by_type["Real"] if v["causality"] == "output"]
        self.settable = [v for v in self.vars if v["causality"] in ("input", "parameter")]

    # -- one call, announced to the parent first (its time limit runs from here) -------------

    def call(self, name, *args):
        os.write(self.report, b"c\n")
        self.stats["calls"] += 1
        status = self.f[name](*args)
        if name not in ("fmi2Instantiate", "fmi2FreeInstance") and status >= DISCARD:
            self.stats["refused"] += 1
        return status

    # -- values --------------------------------------------------------------------------

    def value(self, v, rng):
        lo, hi, start = v["min"], v["max"], v["start"]
        r = rng.random()
        if v["type"] == "Real":
            s = float(start) if start is not None else 0.0
            if r < 0.55:
                span = (hi - lo) if lo is not None and hi is not None else max(abs(s), 1.0)
                x = s + rng.gauss(0.0, 0.02 * span) if rng.random() < 0.5 else s
                if lo is not None and hi is not None:
                    x = min(max(x, lo), hi)
                return x
            if r < 0.75 and lo is not None and hi is not None:
                return rng.uniform(lo, hi)
            if r < 0.85 and lo is not None and hi is not None:
                return rng.choice([lo, hi, math.nextafter(hi, math.inf), math.nextafter(lo, -math.inf)])
            if r < 0.95:
                return rng.choice(EXTREME_REALS)
            return rng.gauss(0.0, 10.0 ** rng.randint(0, 12))
        if v["type"] == "Integer":
            s = int(start) if start is not None else 0
            if r < 0.6:
                return s
            if r < 0.8 and lo is not None and hi is not None:
                return rng.randint(int(lo), int(hi))
            if r < 0.9 and lo is not None and hi is not None:
                return rng.choice([int(lo), int(hi), int(hi) + 1, int(lo) - 1])
            return max(-(2**31), min(2**31 - 1, rng.choice(EXTREME_INTS + [rng.randint(-(2**31), 2**31 - 1)])))
        # Boolean: mostly true/false, sometimes another non-zero integer (true in FMI).
        return rng.choice([0, 1, 1, 0, 2, -1])

    def step_size(self, rng):
        r = rng.random()
        if r < 0.65:
            return 0.006
        if r < 0.8:
            return rng.uniform(0.0005, 0.05)
        if r < 0.88:
            return rng.uniform(0.05, 1.0)
        return rng.choice(EXTREME_STEPS)

    # -- calls on an instance --------------------------------------------------------------

    def set_values(self, c, rng, pool):
        if not pool:
            return
        chosen = rng.sample(pool, min(len(pool), rng.choice([1, 1, 2, 3, 5, 12])))
        for t, setter, ctype in (("Real", "fmi2SetReal", c_double), ("Integer", "fmi2SetInteger", c_int),
                                 ("Boolean", "fmi2SetBoolean", c_int)):
            vs = [v for v in chosen if v["type"] == t]
            if not vs:
                continue
            vrs = [v["vr"] for v in vs]
            vals = [self.value(v, rng) for v in vs]
            if rng.random() < 0.05:
                vrs[0] = rng.choice([len(self.vars) + rng.randint(0, 100), 2**32 - 1])
            n = len(vrs)
            self.call(setter, c, (c_uint * n)(*vrs), n, (ctype * n)(*vals))

    def get_values(self, c, rng):
        t = rng.choice(["Real", "Integer", "Boolean"])
        vs = rng.sample(self.by_type[t], min(len(self.by_type[t]), rng.randint(1, 8))) if self.by_type[t] else []
        vrs = [v["vr"] for v in vs] or [0]
        if rng.random() < 0.05:
            vrs.append(2**32 - 1 - rng.randint(0, 10))
        n = len(vrs)
        getter, ctype = {"Real": ("fmi2GetReal", c_double), "Integer": ("fmi2GetInteger", c_int),
                         "Boolean": ("fmi2GetBoolean", c_int)}[t]
        self.call(getter, c, (c_uint * n)(*vrs), n, (ctype * n)())

    def outputs_finite(self, c):
        n = len(self.outputs)
        if n == 0:
            return True
        out = (c_double * n)()
        if self.call("fmi2GetReal", c, (c_uint * n)(*self.outputs), n, out) > WARNING:
            return True
        return all(math.isfinite(x) for x in out)

    def misc(self, c, rng, states):
        """A call a master makes more rarely, or should not make at all."""
        op = rng.randrange(14)
        if op == 0:
            self.call("fmi2Reset", c)
            return ("time", 0.0)
        if op == 1:
            self.call("fmi2Terminate", c)
        elif op == 2:
            s = c_void_p()
            if self.call("fmi2GetFMUstate", c, byref(s)) <= WARNING and s.value:
                states.append(s)
        elif op == 3 and states:
            if self.call("fmi2SetFMUstate", c, rng.choice(states)) <= WARNING:
                # The FMU's time is the state's now: the master steps on from there.
                value = c_double()
                if self.call("fmi2GetRealStatus", c, 2, byref(value)) <= WARNING:
                    return ("time", value.value)
        elif op == 4:
            self.call("fmi2SetFMUstate", c, None)
        elif op == 5 and states:
            s = states.pop(rng.randrange(len(states)))
            self.call("fmi2FreeFMUstate", c, byref(s))
        elif op == 6 and states:
            s = rng.choice(states)
            size = c_size_t()
            if self.call("fmi2SerializedFMUstateSize", c, s, byref(size)) <= WARNING:
                n = size.value if rng.random() < 0.8 else rng.randint(0, size.value)
                buf = (ctypes.c_char * max(n, 1))()
                if self.call("fmi2SerializeFMUstate", c, s, buf, n) <= WARNING:
                    data = bytearray(buf.raw[:n])
                    if data and rng.random() < 0.5:
                        data[rng.randrange(len(data))] ^= 1 << rng.randrange(8)
                    if rng.random() < 0.3:
                        data = data[: rng.randint(0, len(data))]
                    blob = (ctypes.c_char * max(len(data), 1)).from_buffer_copy(bytes(data) or b"\0")
                    out = c_void_p()
                    if self.call("fmi2DeSerializeFMUstate", c, blob, len(data), byref(out)) <= WARNING and out.value:
                        states.append(out)
        elif op == 7:
            value = c_double()
            self.call("fmi2GetRealStatus", c, rng.choice([0, 1, 2, 3, 99]), byref(value))
        elif op == 8:
            value = c_int()
            self.call("fmi2GetBooleanStatus", c, rng.choice([0, 1, 2, 3, -5]), byref(value))
        elif op == 9:
            names = [b"logStatusError", b"logStatusWarning", b"logCalls", b"nonsense", b""]
            chosen = rng.sample(names, rng.randint(0, 3))
            arr = (c_char_p * max(len(chosen), 1))(*chosen)
            self.call("fmi2SetDebugLogging", c, rng.choice([0, 1]), len(chosen), arr)
        elif op == 10:
            self.call("fmi2GetString", c, (c_uint * 1)(0), 1, (c_char_p * 1)())
        elif op == 11:
            self.call("fmi2EnterInitializationMode", c)
        elif op == 12:
            self.call("fmi2ExitInitializationMode", c)
        else:
            self.call("fmi2DoStep", None, 0.0, 0.006, 1)
        return None

    def instantiate(self, rng):
        guid = self.md.guid.encode() if rng.random() < 0.97 else b"{not-the-guid}"
        name = b"fuzz" if rng.random() < 0.98 else b""
        c = self.call("fmi2Instantiate", name, 1, guid, self.resources if rng.random() < 0.9 else None,
                      byref(self.callbacks), 0, rng.choice([0, 1]))
        return c

    def sequence(self, k, seed):
        rng = random.Random(f"{seed}:{k}")
        self.stats = {"calls": 0, "refused": 0, "accepted_steps": 0, "nonfinite": 0}
        c = self.instantiate(rng)
        if not c:
            return self.stats
        states = []
        t = 0.0
        pure_chaos = rng.random() < 0.15
        # Most sequences begin as a master does (the values set in it still random).
        prologue = not pure_chaos and rng.random() < 0.7
        for n in range(rng.randint(2, 60)):
            r = rng.random()
            if prologue and n == 0:
                phase = "init"
            elif pure_chaos:
                phase = rng.choice(["set", "get", "step", "misc", "init"])
            else:
                phase = "set" if r < 0.3 else "get" if r < 0.45 else "step" if r < 0.8 else "misc" if r < 0.93 else "init"
            if phase == "set":
                params = rng.random() < 0.5
                pool = [v for v in self.settable if (v["causality"] == "parameter") == params]
                self.set_values(c, rng, pool)
            elif phase == "get":
                self.get_values(c, rng)
            elif phase == "init":
                if rng.random() < 0.8:
                    stop = rng.choice([0, 0, 1])
                    self.call("fmi2SetupExperiment", c, 0, 0.0, rng.choice([0.0, 0.0, float("nan"), -1.0]),
                              stop, rng.choice([10.0, 0.01, float("inf")]))
                self.call("fmi2EnterInitializationMode", c)
                if rng.random() < 0.6:
                    self.set_values(c, rng, self.settable)
                self.call("fmi2ExitInitializationMode", c)
                t = 0.0
            elif phase == "step":
                h = self.step_size(rng)
                point = t if rng.random() < 0.92 else rng.choice([t + 1.0, -1.0, float("nan"), t + h])
                if rng.random() < 0.5:
                    self.set_values(c, rng, [v for v in self.settable if v["causality"] == "input"])
                status = self.call("fmi2DoStep", c, point, h, 1)
                if status <= WARNING:
                    t = point + h
                    self.stats["accepted_steps"] += 1
                    if not self.outputs_finite(c):
                        self.stats["nonfinite"] += 1
            else:
                moved = self.misc(c, rng, states)
                if moved:
                    t = moved[1]
        while states:
            self.call("fmi2FreeFMUstate", c, byref(states.pop()))
        self.call("fmi2FreeInstance", c)
        return self.stats


def child_main(args):
    child = Child(args.fmu, args.report_fd)
    for k in range(args.first, args.end):
        os.write(args.report_fd, f"s {k}\n".encode())
        stats = child.sequence(k, args.seed)
        os.write(args.report_fd, ("d " + json.dumps(stats) + "\n").encode())
    os.write(args.report_fd, b"end\n")


def run_fmu(fmu, sequences, seed, batch, timeout, first=0):
    """Runs sequences [first, sequences) in child processes; returns the totals."""
    totals = {"sequences": 0, "crashes": 0, "hangs": 0, "nonfinite": 0, "with_accepted_steps": 0,
              "accepted_steps": 0, "calls": 0, "refused": 0, "failures": []}
    k = first
    started = time.monotonic()
    while k < sequences:
        end = min(k + batch, sequences)
        r, w = os.pipe()
        proc = subprocess.Popen([sys.executable, __file__, "--child", fmu, "--seed", str(seed),
                                 "--first", str(k), "--end", str(end), "--report-fd", str(w)],
                                pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        os.close(w)
        current, buf, finished, hung = k, b"", False, False
        while True:
            ready, _, _ = select.select([r], [], [], timeout)
            if not ready:
                hung = True
                break
            chunk = os.read(r, 65536)
            if not chunk:
                break
            buf += chunk
            *lines, buf = buf.split(b"\n")
            for line in lines:
                if line.startswith(b"s "):
                    current = int(line[2:])
                elif line.startswith(b"d "):
                    s = json.loads(line[2:])
                    totals["sequences"] += 1
                    for key in ("accepted_steps", "calls", "refused", "nonfinite"):
                        totals[key] += s[key]
                    totals["with_accepted_steps"] += s["accepted_steps"] > 0
                    if s["nonfinite"]:
                        totals["failures"].append(f"sequence {current}: non-finite output after an accepted step")
                    current += 1
                elif line == b"end":
                    finished = True
        os.close(r)
        if hung:
            proc.kill()
        proc.wait()
        stderr = proc.stderr.read().decode(errors="replace")[-500:]
        proc.stderr.close()
        if finished and proc.returncode == 0:
            k = end
            continue
        # The sequence under way crashed or hung: count it and go on after it.
        totals["sequences"] += 1
        if hung:
            totals["hangs"] += 1
            totals["failures"].append(f"sequence {current}: no return from a call within {timeout} s")
        else:
            totals["crashes"] += 1
            totals["failures"].append(f"sequence {current}: child exited with {proc.returncode}: {stderr}")
        k = current + 1
    totals["seconds"] = round(time.monotonic() - started, 1)
    return totals


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("fmus", nargs="*")
    p.add_argument("--sequences", type=int, default=1000, help="sequences per FMU")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--batch", type=int, default=250, help="sequences per child process")
    p.add_argument("--timeout", type=float, default=30.0, help="per-call time limit (s)")
    p.add_argument("--jobs", type=int, default=1, help="FMUs fuzzed at once (one child process each)")
    p.add_argument("--json", help="also write the figures to this file")
    p.add_argument("--child", metavar="FMU", dest="fmu", help=argparse.SUPPRESS)
    p.add_argument("--first", type=int, default=0, help=argparse.SUPPRESS)
    p.add_argument("--end", type=int, default=0, help=argparse.SUPPRESS)
    p.add_argument("--report-fd", type=int, help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.fmu:
        child_main(args)
        return 0
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        runs = list(pool.map(lambda fmu: run_fmu(fmu, args.sequences, args.seed, args.batch, args.timeout),
                             args.fmus))
    results, bad = {}, False
    for fmu, r in zip(args.fmus, runs):
        results[os.path.basename(fmu)] = r
        ok = (r["crashes"] == 0 and r["hangs"] == 0 and r["nonfinite"] == 0
              and 2 * r["with_accepted_steps"] >= r["sequences"])
        bad |= not ok
        print(f"{os.path.basename(fmu)}: {r['sequences']} sequences (seed {args.seed}) in {r['seconds']} s: "
              f"{r['crashes']} crashes, {r['hangs']} hangs, {r['nonfinite']} non-finite outputs after an accepted step; "
              f"{r['with_accepted_steps']} sequences reached accepted steps ({r['accepted_steps']} steps); "
              f"{r['calls']} calls, {r['refused']} refused{'' if ok else '  <-- FAILED'}")
        for f in r["failures"][:10]:
            print("  " + f)
    if args.json:
        os.makedirs(os.path.dirname(args.json) or ".", exist_ok=True)
        with open(args.json, "w") as out:
            json.dump(results, out, indent=1)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
