"""Ctrl-C is never lost, whenever garbage collection runs (issue 10, item 6)."""

from __future__ import annotations

import gc
import json
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import psutil
import pytest
import yaml

from mocct_smt.api import solve
from mocct_smt.generate import generate_instance
from mocct_smt.interrupt import requested, sigint_guard
from mocct_smt.model import Instance
from mocct_smt.plan import Status
from mocct_smt.validate import validate_steps
from tests.isolated import (
    child_env,
    kill_session,
    left_behind,
    run_in_child,
    tree_of,
    wait_for_children,
)

ROOT = Path(__file__).resolve().parents[1]
CLI = [sys.executable, "-m", "mocct_smt.cli"]


def _sigint_default() -> None:
    """In the child: SIGINT as an interactive shell leaves it (a background job inherits it ignored)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _sigint_inside_a_finalizer() -> None:
    """Ctrl-C arriving while the main thread runs a finalizer: its KeyboardInterrupt is swallowed."""

    class Finalized:
        def __del__(self) -> None:
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)  # the handler runs here, inside __del__

    Finalized()  # dropped at once: __del__ runs now


def _child_finalizer_with_guard() -> dict[str, bool]:
    """In a child: a Ctrl-C lost in ``__del__`` under the guard; whether it came back, and the flag around it."""
    seen = {"raised": False, "requested": False}
    try:
        with sigint_guard():
            _sigint_inside_a_finalizer()
            seen["requested"] = requested()
            deadline = time.perf_counter() + 10
            while time.perf_counter() < deadline:  # without the guard, this loop runs to the end
                time.sleep(0.01)
    except KeyboardInterrupt:
        seen["raised"] = True
    seen["requested_after"] = requested()
    return seen


def test_an_interrupt_swallowed_by_a_finalizer_is_raised_again() -> None:
    """Tests that a KeyboardInterrupt lost in ``__del__`` reaches the code that runs next (in a child process)."""
    assert run_in_child(_child_finalizer_with_guard) == {"raised": True, "requested": True, "requested_after": False}


def _child_finalizer_without_guard() -> dict[str, object]:
    """In a child: a Ctrl-C lost in ``__del__`` with Python's own handler; whether it came back, and what was dropped."""
    dropped: list[str] = []
    sys.unraisablehook = lambda u: dropped.append(getattr(u.exc_type, "__name__", "?"))
    raised = False
    try:
        _sigint_inside_a_finalizer()
        time.sleep(0.1)
    except KeyboardInterrupt:
        raised = True
    return {"raised": raised, "dropped": dropped}


def test_without_the_guard_the_finalizer_swallows_it() -> None:
    """Tests the premise of the test above: Python's own handler loses this interrupt (dropped as unraisable, never raised)."""
    assert run_in_child(_child_finalizer_without_guard) == {"raised": False, "dropped": ["KeyboardInterrupt"]}


def _child_search_with_ctrl_c_in_gc(engine: str, n: int) -> tuple[dict, object]:
    """In a child: ``engine`` on an instance it cannot finish at once, a Ctrl-C landing in a gc callback a second in."""
    armed = threading.Event()

    def callback(phase: str, info: dict) -> None:
        if phase == "start" and armed.is_set():
            armed.clear()
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)  # KeyboardInterrupt raised in the gc callback: printed and dropped

    data = generate_instance(n, 2, 3)
    gc.callbacks.append(callback)
    timer = threading.Timer(1.0, armed.set)
    timer.start()
    try:
        result = solve(Instance.from_dict(data), engine, time_limit=60)  # the backstop: without the fix it ends here
    finally:
        timer.cancel()
        gc.callbacks.remove(callback)
    return data, result


@pytest.mark.parametrize("engine", ["astar", "exact"])
def test_ctrl_c_lost_in_garbage_collection_still_stops_the_search(engine: str) -> None:
    """Tests that a search stops as interrupted when the SIGINT lands in a gc callback (in a child process)."""
    # an instance neither engine can finish in the second before the SIGINT
    # (astar proves n = 7 of this setting in about a second)
    data, result = run_in_child(_child_search_with_ctrl_c_in_gc, engine, 12 if engine == "astar" else 7)
    assert result.stats["stopped"] == "interrupted"
    assert result.status in (Status.FEASIBLE, Status.UNKNOWN)
    if result.steps is not None:
        validate_steps(Instance.from_dict(data), result.steps)


def test_a_second_ctrl_c_ends_the_process() -> None:
    """Tests that with hard_exit a second SIGINT kills the process, even if the first was ignored."""
    script = textwrap.dedent(
        """
        import time
        from mocct_smt.interrupt import sigint_guard
        with sigint_guard(hard_exit=True):
            end = time.time() + 60
            ready = False
            while time.time() < end:
                try:
                    if not ready:  # inside the try: a Ctrl-C right after it is caught
                        ready = True
                        print("ready", flush=True)
                    time.sleep(0.01)
                except KeyboardInterrupt:
                    print("first", flush=True)  # an engine that carries on
        print("not killed", flush=True)
        """
    )
    proc = subprocess.Popen(
        [sys.executable, "-c", script],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=ROOT,
        preexec_fn=_sigint_default,
    )
    assert proc.stdout is not None
    assert proc.stdout.readline().strip() == "ready"
    proc.send_signal(signal.SIGINT)
    assert proc.stdout.readline().strip() == "first"
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=30)
    assert proc.returncode == -signal.SIGINT
    assert "not killed" not in out
    assert err.strip() == "mocct-smt: interrupted again, stopping at once"


def test_a_second_ctrl_c_leaks_no_semaphore() -> None:
    """Tests that a second Ctrl-C, ending a process that holds a multiprocessing queue (auto's helpers' queue), leaves
    no named semaphore to multiprocessing's resource tracker, which warned "leaked semaphore objects" (issue 34, item 14).
    """
    script = textwrap.dedent(
        """
        import multiprocessing as mp, time
        from mocct_smt.interrupt import sigint_guard
        if __name__ == "__main__":
            with sigint_guard(hard_exit=True):
                queue = mp.get_context("spawn").Queue()  # two semaphores and a lock, as auto's race has
                queue.put(1)
                end = time.time() + 60
                ready = False
                while time.time() < end:
                    try:
                        if not ready:
                            ready = True
                            print("ready", flush=True)
                        time.sleep(0.01)
                    except KeyboardInterrupt:
                        print("first", flush=True)
        """
    )
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            cwd=ROOT, preexec_fn=_sigint_default)
    assert proc.stdout is not None
    assert proc.stdout.readline().strip() == "ready"
    proc.send_signal(signal.SIGINT)
    assert proc.stdout.readline().strip() == "first"
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=30)  # the resource tracker shares stderr: its warning would be in it
    assert proc.returncode == -signal.SIGINT
    assert err == "mocct-smt: interrupted again, stopping at once\n"


def test_the_semaphore_cleanup_is_the_one_multiprocessing_registers() -> None:
    """Tests the one adapter to multiprocessing's internals (interrupt._release_semaphores): a semaphore registers a
    Finalize whose callback is SemLock._cleanup with its name (fails loudly if CPython changes this; the semaphores of
    this test process are left alone, the child above shows the release)."""
    import multiprocessing as mp
    from multiprocessing import synchronize, util

    lock = mp.get_context("spawn").Lock()
    name = lock._semlock.name  # type: ignore[attr-defined]
    mine = [f for f in list(util._finalizer_registry.values())  # type: ignore[attr-defined]
            if getattr(f, "_callback", None) is synchronize.SemLock._cleanup and getattr(f, "_args", None) == (name,)]
    assert len(mine) == 1, "no SemLock._cleanup finalizer: interrupt._release_semaphores no longer finds the semaphores"


#: Code run by a string ``exec`` that is interrupted inside it (the interrupt lands in the sleep).
_INTERRUPTED_EXEC = "import os, signal, time\nos.kill(os.getpid(), signal.SIGINT)\ntime.sleep(10)"


def test_an_interrupt_caught_after_a_string_exec_ends_the_process_by_sigint() -> None:
    """Tests the premise of the fix below: CPython ends a process by SIGINT if a caught interrupt left a string exec."""
    script = textwrap.dedent(f"""
        import signal
        signal.signal(signal.SIGINT, signal.default_int_handler)
        try:
            exec({_INTERRUPTED_EXEC!r})
        except KeyboardInterrupt:
            print("caught", flush=True)
    """)
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60)
    assert (proc.stdout, proc.returncode) == ("caught\n", -signal.SIGINT)


def _child_ctrl_c_inside_a_string_exec(engine: str) -> object:
    """In a child: ``engine``'s Ctrl-C lands in a string ``exec`` (as in a lazy import or a new namedtuple); the result."""
    from mocct_smt.deadline import Deadline

    reason = Deadline.reason
    calls = [0]

    def reason_interrupted_once(self: Deadline) -> str | None:
        calls[0] += 1
        if calls[0] == 50:
            exec(_INTERRUPTED_EXEC)
        return reason(self)

    Deadline.reason = reason_interrupted_once  # type: ignore[method-assign]
    return solve(Instance.from_dict(generate_instance(12, 2, 3)), engine, time_limit=60)


@pytest.mark.parametrize("engine", ["astar", "exact"])
def test_ctrl_c_inside_a_string_exec_leaves_a_normal_exit(engine: str) -> None:
    """Tests that a solve stopped by a Ctrl-C that landed in a string exec returns, and its process exits normally.

    Before, the interpreter ended the child by SIGINT after the solve had
    returned its plan (``run_in_child`` fails on that exit).
    """
    result = run_in_child(_child_ctrl_c_inside_a_string_exec, engine)
    assert result.stats["stopped"] == "interrupted"
    assert result.status in (Status.FEASIBLE, Status.UNKNOWN)
    if result.steps is not None:
        validate_steps(Instance.from_dict(generate_instance(12, 2, 3)), result.steps)


def test_cli_ctrl_c_prints_the_best_plan_so_far(tmp_path: Path) -> None:
    """Tests that Ctrl-C during ``solve`` ends with the result so far, no traceback."""
    inst = tmp_path / "seven.yaml"
    inst.write_text(yaml.safe_dump(generate_instance(7, 2, 3)))
    out = tmp_path / "plan.json"
    proc = subprocess.Popen(
        [*CLI, "solve", str(inst), "--engine", "exact", "--time-limit", "120", "--json", "--progress", "-o", str(out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=ROOT,
        preexec_fn=_sigint_default,
    )
    try:
        assert proc.stderr is not None
        # the first progress line: the imports and the load are done, the search runs (no guess at how long that takes)
        first = proc.stderr.readline()
        assert "exact" in first, first
        proc.send_signal(signal.SIGINT)
        stdout, rest = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    stderr = first + rest
    assert "Traceback" not in stderr

    doc = json.loads(stdout)
    assert doc["stats"]["stopped"] == "interrupted"
    assert proc.returncode == (0 if doc["status"] == "feasible" else 4)
    assert json.loads(out.read_text()) == doc


# ---------------------------------------------------------------------- SIGTERM and SIGHUP (issue 23, item 6)


def _big_instance(tmp_path: Path) -> Path:
    """An instance that no engine solves in seconds (auto starts its smt helper on it)."""
    path = tmp_path / "twelve.yaml"
    path.write_text(yaml.safe_dump(generate_instance(12, 2, 0)))
    return path


def _has_engine_child(procs: list[psutil.Process]) -> bool:
    """Whether a child that runs an engine (multiprocessing's or the batch's) is among ``procs``."""
    for p in procs:
        try:
            line = " ".join(p.cmdline())
        except psutil.Error:
            continue
        if "spawn_main" in line or "mocct_smt.batch" in line:
            return True
    return False


def _signal_the_cli(argv: list[str], sig: signal.Signals, settle: float = 1.0) -> tuple[int, str, str, list[psutil.Process]]:
    """Run the command line, send ``sig`` once an engine runs in a child process; its exit code, output and tree."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "mocct_smt", *argv], cwd=ROOT, env=child_env(),
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True,
    )
    try:
        wait_for_children(proc.pid, _has_engine_child)
        time.sleep(settle)  # the child is past its imports
        tree = tree_of(proc.pid)
        assert _has_engine_child(tree), "no engine ran in a child process"
        proc.send_signal(sig)  # to this process only, as kill -TERM PID does
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            kill_session(proc)
    return proc.returncode, out, err, tree


def _check_the_honest_result(code: int, out: str, err: str, tree: list[psutil.Process], sig: signal.Signals) -> None:
    assert "Traceback (most recent call last)" not in err.split("Exception ignored")[0], err
    doc = json.loads(out)
    assert doc["status"] in ("feasible", "unknown")
    assert doc["stats"]["stopped"] == "interrupted" and doc["stats"]["signal"] == sig.name
    assert code == (0 if doc["status"] == "feasible" else 4)
    assert left_behind(tree) == [], "a process of the solve's tree outlived it"


def test_sigterm_stops_auto_and_its_helpers(tmp_path: Path) -> None:
    """Tests that SIGTERM to ``solve --engine auto`` ends it like Ctrl-C (best plan, stopped, exit 0/4) with no process of its tree left."""
    argv = ["solve", str(_big_instance(tmp_path)), "--engine", "auto", "--time-limit", "120", "--json"]
    _check_the_honest_result(*_signal_the_cli(argv, signal.SIGTERM), signal.SIGTERM)


@pytest.mark.slow
def test_sighup_stops_auto_and_its_helpers(tmp_path: Path) -> None:
    """Tests that SIGHUP (a closed terminal) to ``solve --engine auto`` ends it like Ctrl-C, writing -o, with no process left."""
    plan = tmp_path / "plan.json"
    argv = ["solve", str(_big_instance(tmp_path)), "--engine", "auto", "--time-limit", "120", "--json", "-o", str(plan)]
    code, out, err, tree = _signal_the_cli(argv, signal.SIGHUP)
    _check_the_honest_result(code, out, err, tree, signal.SIGHUP)
    assert json.loads(plan.read_text()) == json.loads(out)


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGHUP])
def test_a_signal_stops_a_batch_and_its_worker(tmp_path: Path, sig: signal.Signals) -> None:
    """Tests that SIGTERM or SIGHUP to ``batch --workers 1`` ends it like Ctrl-C (exit 4, a resumable file) with no worker or run left."""
    out = tmp_path / "out.csv"
    argv = ["batch", str(_big_instance(tmp_path)), "--engine", "auto", "--workers", "1",
            "--time-limit", "120", "-o", str(out)]
    code, _, err, tree = _signal_the_cli(argv, sig, settle=2.0)
    assert code == 4, err
    assert "run again to resume" in err
    assert out.read_text().startswith("instance,engine,status")
    assert left_behind(tree) == [], "a worker or a run outlived the batch"


@pytest.mark.slow
def test_a_second_sigterm_ends_auto_at_once_with_its_helpers(tmp_path: Path) -> None:
    """Tests that a second SIGTERM ends the process killed by SIGTERM, and its helpers with it."""
    argv = ["solve", str(_big_instance(tmp_path)), "--engine", "auto", "--time-limit", "120", "--json"]
    proc = subprocess.Popen(
        [sys.executable, "-m", "mocct_smt", *argv], cwd=ROOT, env=child_env(),
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True,
    )
    try:
        wait_for_children(proc.pid, _has_engine_child)
        time.sleep(1.0)
        tree = tree_of(proc.pid)
        proc.send_signal(signal.SIGTERM)
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            kill_session(proc)
    # the second signal may land while the first is still being raised: then the first one's result comes
    assert proc.returncode in (-signal.SIGTERM, 0, 4), err
    assert left_behind(tree) == []


def _orphan_helper_script() -> str:
    return textwrap.dedent(
        """
        import multiprocessing as mp, sys, time

        def helper():
            from mocct_smt.interrupt import exit_with_parent
            exit_with_parent(poll=0.05)
            time.sleep(120)

        if __name__ == "__main__":
            p = mp.get_context("spawn").Process(target=helper, daemon=True)
            p.start()
            print(p.pid, flush=True)
            time.sleep(120)
        """
    )


def test_a_helper_exits_when_its_parent_is_killed(tmp_path: Path) -> None:
    """Tests exit_with_parent: a child process ends by itself once its parent died of SIGKILL (no cleanup ran)."""
    script = tmp_path / "parent.py"
    script.write_text(_orphan_helper_script())
    proc = subprocess.Popen([sys.executable, str(script)], cwd=ROOT, env=child_env(),
                            stdout=subprocess.PIPE, text=True, start_new_session=True)
    try:
        assert proc.stdout is not None
        helper = psutil.Process(int(proc.stdout.readline()))
        proc.kill()
        proc.wait(timeout=30)
        assert left_behind([helper]) == []
    finally:
        kill_session(proc)


def _guard_handlers(sighup_ignored: bool) -> dict[str, str]:
    """In a child: the SIGTERM and SIGHUP handlers inside and after a terminating guard."""
    from mocct_smt import interrupt

    if sighup_ignored:
        signal.signal(signal.SIGHUP, signal.SIG_IGN)  # as nohup leaves it

    def name(h: object) -> str:
        return {signal.SIG_DFL: "default", signal.SIG_IGN: "ignored"}.get(h, "guard")  # type: ignore[call-overload]

    seen = {}
    with interrupt.sigint_guard(hard_exit=True, terminate=True):
        seen["inside"] = f"{name(signal.getsignal(signal.SIGTERM))},{name(signal.getsignal(signal.SIGHUP))}"
        try:
            os.kill(os.getpid(), signal.SIGTERM)
            time.sleep(5)
            seen["raised"] = "no"
        except KeyboardInterrupt:
            seen["raised"] = "yes"
        seen["requested"] = str(interrupt.requested())
        seen["received"] = str(interrupt.received())
    seen["after"] = f"{name(signal.getsignal(signal.SIGTERM))},{name(signal.getsignal(signal.SIGHUP))}"
    return seen


@pytest.mark.parametrize("sighup_ignored", [False, True])
def test_the_guard_makes_sigterm_a_ctrl_c_and_leaves_an_ignored_sighup(sighup_ignored: bool) -> None:
    """Tests that the terminating guard turns SIGTERM into a KeyboardInterrupt, keeps an ignored SIGHUP (nohup) ignored, and puts both back."""
    seen = run_in_child(_guard_handlers, sighup_ignored)
    hup = "ignored" if sighup_ignored else "guard"
    assert seen["inside"] == f"guard,{hup}"
    assert seen["raised"] == "yes" and seen["requested"] == "True" and seen["received"] == "SIGTERM"
    assert seen["after"] == f"default,{'ignored' if sighup_ignored else 'default'}"


def _runs_a_planner(procs: list[psutil.Process]) -> bool:
    """Whether a planner's search (the Fast Downward driver's ``downward`` binary) is among ``procs``."""
    for p in procs:
        try:
            name = " ".join(p.cmdline())
        except psutil.Error:
            continue
        if "downward" in name and "fast-downward.py" not in name:
            return True
    return False


def test_ctrl_c_stops_a_pddl_planner_with_an_honest_result(tmp_path: Path) -> None:
    """Tests that Ctrl-C to ``solve --engine pddl:symk-opt`` while SymK searches ends it like the time limit: stats
    ``stopped: interrupted`` (and ``planner_status: interrupted``), exit 4, no planner process left."""
    inst = tmp_path / "six.yaml"
    inst.write_text(yaml.safe_dump(generate_instance(6, 2, 0, combine="sum")))
    argv = ["solve", str(inst), "--engine", "pddl:symk-opt", "--time-limit", "300", "--json"]
    proc = subprocess.Popen(
        [sys.executable, "-m", "mocct_smt", *argv], cwd=ROOT, env=child_env(),
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True,
    )
    try:
        below = wait_for_children(proc.pid, _runs_a_planner, within=120)
        assert _runs_a_planner(below), "SymK's search never started"
        tree = tree_of(proc.pid)
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            kill_session(proc)
    assert "Traceback" not in err, err
    doc = json.loads(out)
    assert doc["status"] == "unknown" and proc.returncode == 4
    assert doc["stats"]["stopped"] == "interrupted" and doc["stats"]["planner_status"] == "interrupted"
    assert left_behind(tree) == [], "a planner process outlived the solve"
