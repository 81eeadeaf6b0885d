"""Chapter kernels of ``make test`` forked from a process that has already imported what the
chapters import (issue #15).

A chapter kernel spends about 2.5 s before its first cell's own work: the interpreter and
ipykernel start (0.7 s), then the chapter's first cell imports NumPy, pandas, Matplotlib,
numba, IPython's display machinery and the library (about 1.8 s). The suite starts some thirty
kernels (nbval's, papermill's through the pipeline and the command line, nbclient's). Here
each xdist worker starts one *zygote* (``python kernel_fork.py serve SOCKET``) that imports
those modules once and then waits; a kernel is a ``fork()`` of it that runs ipykernel as
``python -m ipykernel_launcher`` would, so that its imports are already done.

Jupyter starts a kernel from its kernelspec; the test session's kernelspec ``python3``
(:func:`install_kernelspec`, first on ``JUPYTER_PATH``) runs this file as a *launcher*
(``python kernel_fork.py launch -f CONNECTION_FILE``), which:

1. sends the zygote its arguments, working folder, environment and standard streams (the
   file descriptors, over the Unix socket);
2. gets the forked kernel's pid, forwards SIGINT and SIGTERM to it, and waits until the
   kernel exits (the socket's end of file), then exits with it;
3. falls back to ``exec`` of ``python -m ipykernel_launcher`` (a kernel as without this file)
   when there is no zygote, when it does not answer, or when the kernel's environment
   differs from the zygote's in anything but :data:`PER_KERNEL` (a variable read at import
   time, such as ``PYTHONPATH`` or ``NUMBA_NUM_THREADS``, would not reach modules the zygote
   has imported).

A kernel killed by Jupyter (the pipeline's and nbval's kernels are killed once their notebook
has run) is the launcher's death: the forked kernel's watchdog thread sees the socket close
and ends the kernel at once (``os._exit``), as the kill would have. A kernel that shuts down on
request exits normally (its ``atexit`` handlers run). The zygote holds no Python thread, no
ZeroMQ context and no event loop when it forks: it imports, and it loads the engine's compiled
functions from numba's cache (:func:`_load_compiled`) when numba's threading layer survives a
fork (``make test`` chooses ``workqueue``; the OpenMP layer does not, and then nothing is
loaded); it makes no engine call.

``SUSPENSION_TEST_KERNEL_FORK=0`` switches it off (kernels started as without it).
"""

from __future__ import annotations

import importlib.util
import json
import os
import signal
import socket
import sys
import threading
import time
import types

#: The environment variable that holds the zygote's socket path (set by the test session).
SOCKET_ENV = "SUSPENSION_TEST_KERNEL_ZYGOTE"
#: Variables a kernel may have that the zygote did not, or with other values: set per kernel
#: by Jupyter, pytest and the tests, and read at run time only.
PER_KERNEL = (
    "JPY_",
    "SUSPENSION_RESULTS_DIR",
    "PYTEST_CURRENT_TEST",
    "COLUMNS",
    "LINES",
    "SUSPENSION_TEST_KERNEL_FORK_LOG",
)
#: How long a launcher waits for the zygote's answer before it starts the kernel itself, s.
ANSWER_TIMEOUT_S = 10.0
#: How long a launcher waits for a zygote that is still importing (its socket not yet
#: there), s: it needs about 2 s; beyond, the kernel starts as without it.
READY_TIMEOUT_S = 6.0
#: Suffix of the file a zygote whose imports failed leaves beside its socket's path.
FAILED = ".failed"


def _log(line: str) -> None:
    """A line in the zygote's log (``SUSPENSION_TEST_KERNEL_FORK_LOG``, if set)."""
    path = os.environ.get("SUSPENSION_TEST_KERNEL_FORK_LOG")
    if path:
        with open(path, "a", encoding="utf-8") as f:
            f.write(f"{os.getpid()} {line}\n")


def _own_kernel(args: list[str]) -> None:
    """Become the kernel without the zygote (the command of ipykernel's own kernelspec)."""
    os.execv(
        sys.executable, [sys.executable, "-Xfrozen_modules=off", "-m", "ipykernel_launcher", *args]
    )


def _read_line(conn: socket.socket, data: bytes = b"") -> bytes:
    """``data`` and what ``conn`` sends after it, up to a newline (or the end)."""
    while not data.endswith(b"\n"):
        more = conn.recv(1 << 16)
        if not more:
            break
        data += more
    return data


def _differs(env: dict[str, str], zygote_env: dict[str, str]) -> list[str]:
    keys = set(env) | set(zygote_env)
    return sorted(
        k for k in keys if not k.startswith(PER_KERNEL) and env.get(k) != zygote_env.get(k)
    )


def _wait_closed(conn: socket.socket) -> None:
    """Block until the other end of ``conn`` closes (its process exited or was killed)."""
    try:
        while conn.recv(64):
            pass
    except OSError:
        pass


def launch(args: list[str]) -> None:
    """The kernelspec's command: have the zygote fork the kernel, or start it here."""
    path = os.environ.get(SOCKET_ENV)
    if not path or os.environ.get("SUSPENSION_TEST_KERNEL_FORK") == "0":
        _own_kernel(args)
    # A kernel started while the zygote still imports waits for it (it is about as quick as
    # an ordinary kernel's own imports); a zygote that failed leaves its marker at once.
    deadline = time.monotonic() + READY_TIMEOUT_S
    while not os.path.exists(path) and not os.path.exists(path + FAILED):
        if time.monotonic() > deadline:
            break
        time.sleep(0.02)
    conn = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        conn.settimeout(ANSWER_TIMEOUT_S)
        conn.connect(path)
        request = {"args": args, "cwd": os.getcwd(), "env": dict(os.environ)}
        socket.send_fds(conn, [json.dumps(request).encode() + b"\n"], [0, 1, 2])
        answer = _read_line(conn)
        pid = int(answer) if answer.strip() else 0
    except (OSError, ValueError) as error:
        _log(f"launcher: no zygote ({error!r})")
        pid = 0
    if pid <= 0:  # no zygote, or it refused (another environment): an ordinary kernel
        conn.close()
        _own_kernel(args)

    def forward(signum, _frame):
        try:
            os.kill(pid, signum)
        except ProcessLookupError:
            pass

    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, forward)
    conn.settimeout(None)
    _wait_closed(conn)
    sys.exit(0)


def _preload() -> None:
    """Import what the chapters' first cells import (modules only: no compiled call)."""
    import ipykernel.ipkernel  # noqa: F401
    import ipykernel.kernelapp  # noqa: F401
    import IPython  # noqa: F401
    import matplotlib
    import matplotlib.pyplot  # noqa: F401  (not the inline backend: it hooks into a shell)
    import numba  # noqa: F401
    import numpy  # noqa: F401
    import pandas  # noqa: F401

    import suspension_lib.dampers.experiments  # noqa: F401
    import suspension_lib.design  # noqa: F401
    import suspension_lib.model.harmonic  # noqa: F401
    import suspension_lib.model.transient  # noqa: F401
    import suspension_lib.performance.indices  # noqa: F401
    import suspension_lib.plotting  # noqa: F401
    import suspension_lib.reproduction.scorecard  # noqa: F401
    import suspension_lib.stochastic.linearization  # noqa: F401
    import suspension_lib.stochastic.montecarlo  # noqa: F401
    import suspension_lib.sweep  # noqa: F401

    del matplotlib
    _load_compiled()


#: numba's threading layers that survive a ``fork()`` once started (numba's documentation,
#: *The Threading Layers*). GNU OpenMP (``omp``, numba's choice here when TBB is missing) does
#: not: a child forked after it started terminates ("fork() called from a process already
#: using GNU OpenMP, this is unsafe"). ``make test`` sets ``NUMBA_THREADING_LAYER=workqueue``.
FORK_SAFE_LAYERS = ("workqueue", "tbb", "forksafe", "safe")


def digest_dispatchers() -> list:
    """The imported compiled functions of the package that numba caches in the digest folder
    (``suspension_lib.model._cache.njit_cached``), each once."""
    from numba.core.registry import CPUDispatcher

    from suspension_lib.model._cache import _DigestFunctionCache

    found = {}
    for name, module in list(sys.modules.items()):
        if name.startswith("suspension_lib."):
            for value in list(vars(module).values()):
                if isinstance(value, CPUDispatcher) and isinstance(
                    getattr(value, "_cache", None), _DigestFunctionCache
                ):
                    found[id(value)] = value
    return list(found.values())


def _load_compiled() -> None:
    """Load the engine's compiled functions from numba's on-disk cache into the zygote, so
    that a kernel does not load them again (what a chapter's first engine call spends: about
    0.4 s for the steady-state grid, 0.5 s for all 47 entries of the cache).

    Only what the cache holds for this machine and these sources is loaded (the index key of
    numba's cache: signature, target, bytecode), never compiled: an entry point missing from
    the cache is compiled where it is first called, as without the zygote. Loading starts
    numba's threading layer (the code is linked against it), so nothing is loaded unless the
    layer survives a fork (:data:`FORK_SAFE_LAYERS`).
    """
    import numba

    if str(numba.config.THREADING_LAYER).lower() not in FORK_SAFE_LAYERS:
        return
    for dispatcher in digest_dispatchers():
        cache, codegen = dispatcher._cache, dispatcher.targetctx.codegen()
        for key in cache._cache_file._load_index():
            if key == cache._index_key(key[0], codegen):  # this machine's, these sources
                dispatcher.compile(key[0])


def _as_in_a_kernel() -> None:
    """Give back what the zygote's imports took from being made outside a kernel.

    pandas chooses two defaults when it is imported: ``display.max_columns``, 20 in a
    Jupyter kernel and 0 (fit the terminal) elsewhere (``pandas.core.config_init``), and
    ``display.encoding``, the encoding of ``sys.stdout`` (in a kernel, ipykernel's stream's).
    ``tests/test_kernel_fork.py`` compares what a chapter can see (options, rcParams,
    warnings filters, paths, environment) in a forked and in an ordinary kernel.
    """
    pandas = sys.modules.get("pandas")
    if pandas is None:
        return
    from ipykernel.iostream import OutStream
    from pandas._config import config, display

    stdout = sys.stdout
    sys.stdout = types.SimpleNamespace(encoding=OutStream.encoding)
    try:
        encoding = display.detect_console_encoding()
    finally:
        sys.stdout = stdout
    for key, value in (("display.max_columns", 20), ("display.encoding", encoding)):
        config._registered_options[key] = config._registered_options[key]._replace(defval=value)
        pandas.reset_option(key)


def _kernel(conn: socket.socket, request: dict, fds: list[int]) -> None:
    """In the forked child: become the kernel of ``request``; never returns."""
    for target, fd in enumerate(fds):
        os.dup2(fd, target)
        os.close(fd)
    signal.signal(signal.SIGCHLD, signal.SIG_DFL)
    os.chdir(request["cwd"])
    os.environ.clear()
    os.environ.update(request["env"])
    # ``python -m ipykernel_launcher``'s path: ipykernel_launcher drops the working folder
    # that -m puts first; this script's folder stands there in the zygote.
    del sys.path[0]

    def watchdog():
        # The launcher's end closes when it exits or is killed: the kernel goes with it.
        _wait_closed(conn)
        os._exit(1)

    threading.Thread(target=watchdog, daemon=True).start()
    _as_in_a_kernel()
    # ipykernel reads JPY_PARENT_PID into a class default when it is imported (here, in the
    # zygote, before Jupyter set it for this kernel): given as configuration instead.
    parent = int(os.environ.get("JPY_PARENT_PID") or 0)
    sys.argv = [
        importlib.util.find_spec("ipykernel_launcher").origin,
        *request["args"],
        f"--IPKernelApp.parent_handle={parent}",
    ]
    code = 0
    try:
        from ipykernel import kernelapp

        kernelapp.launch_new_instance()
    except SystemExit as stop:
        code = stop.code if isinstance(stop.code, int) else 0
    finally:
        sys.stdout.flush()
        sys.stderr.flush()
    sys.exit(code)


def serve(path: str) -> None:
    """The zygote: import, then fork a kernel for each launcher that connects."""
    zygote_env = dict(os.environ)
    # The kernels' backend, as ipykernel sets it before a kernel's first cell (Matplotlib
    # reads it at import; a kernel's environment gets it from ipykernel again).
    os.environ.setdefault("MPLBACKEND", "module://matplotlib_inline.backend_inline")
    try:
        _preload()
    except BaseException:
        open(path + FAILED, "w").close()
        raise
    os.environ.clear()
    os.environ.update(zygote_env)
    signal.signal(signal.SIGCHLD, signal.SIG_IGN)  # the kernels are reaped by the system
    server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    server.bind(path)
    server.listen(16)
    print("ready", flush=True)
    while True:
        conn, _ = server.accept()
        try:
            conn.settimeout(ANSWER_TIMEOUT_S)
            data, fds, _flags, _addr = socket.recv_fds(conn, 1 << 20, 3)
            request = json.loads(_read_line(conn, data))
            conn.settimeout(None)
        except (OSError, ValueError):
            conn.close()
            continue
        differs = _differs(request["env"], zygote_env)
        if len(fds) != 3 or differs:
            _log(f"refused (environment differs: {', '.join(differs)})")
            for fd in fds:
                os.close(fd)
            conn.sendall(b"0\n")
            conn.close()
            continue
        pid = os.fork()
        if pid == 0:
            server.close()
            _kernel(conn, request, fds)
        _log(f"forked {pid}")
        for fd in fds:
            os.close(fd)
        conn.sendall(f"{pid}\n".encode())
        conn.close()


def install_kernelspec(folder: str) -> str:
    """Write the kernelspec ``python3`` whose kernels this file launches into
    ``folder/kernels/python3`` (ipykernel's own, with the command replaced); returns the
    folder for ``JUPYTER_PATH``."""
    from jupyter_client.kernelspec import KernelSpecManager

    spec = KernelSpecManager().get_kernel_spec("python3").to_dict()
    spec["argv"] = [sys.executable, os.path.abspath(__file__), "launch", "-f", "{connection_file}"]
    target = os.path.join(folder, "kernels", "python3")
    os.makedirs(target, exist_ok=True)
    with open(os.path.join(target, "kernel.json"), "w", encoding="utf-8") as f:
        json.dump(spec, f, indent=1)
    return folder


if __name__ == "__main__":
    if sys.argv[1] == "serve":
        serve(sys.argv[2])
    else:
        launch(sys.argv[2:])
