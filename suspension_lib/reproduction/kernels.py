"""How the chapter notebooks' Jupyter kernels are started and stopped: over Unix-domain
sockets, and stopped at once when their last cell has run (:data:`SHUTDOWN`).

Over TCP (Jupyter's default), jupyter_client picks a kernel's five ports by binding port 0
on the loopback interface and closing the socket again; the kernel binds them a moment
later, when it has started. A process that binds or connects in between (a Dask cluster
opening its connections, another kernel being started) can be given one of those ports by
the operating system, and the kernel then dies with ``ZMQError: Address already in use``,
which its manager reports as "Kernel died before replying to kernel_info". Two kernels
started at the same moment can also be handed the same free port. ``make test`` starts
kernels on both workers and runs the Dask sweeps beside them. On 2026-12-24, over TCP, two
of its five runs lost a kernel: nbval's ch4 kernel died as the Dask tests started their
clusters (all 19 cells errored; nbval discards the kernel's own error output), and ch6's,
started at the same moment as ch8's, never answered ("Kernel didn't respond in 60 seconds",
23 errors; the cause of that one is inferred, not seen). Measured with
``benchmarks/bench_kernel_start.py``: beside a process that opens loopback listeners and
connections, 8 of 40 kernel starts died over TCP, none of 40 over Unix sockets, in the same
run (benchmarks/results/kernel_start.txt).

On POSIX systems the kernels therefore talk over Unix-domain sockets (ZeroMQ's ``ipc``
transport), in a private temporary folder, one socket prefix per kernel: a file name
cannot be taken by an unrelated process the way a port can. jupyter_client deletes a
kernel's socket files when it shuts the kernel down, and :func:`kernel_sockets` removes the
folder. Elsewhere (Windows) the kernels keep Jupyter's TCP default.
"""

from __future__ import annotations

import contextlib
import itertools
import os
import shutil
import tempfile
from collections.abc import Callable, Iterator
from typing import Any

#: Whether kernels are started over Unix-domain sockets here (POSIX), else over TCP.
UNIX_SOCKETS: bool = os.name == "posix"

#: Longest socket path used, bytes (below the 104 of macOS's ``sun_path``, for its NUL).
MAX_SOCKET_PATH: int = 100

#: How nbclient (and so papermill) stops a kernel once its notebook has run: ``"immediate"``,
#: killed, not asked to shut down. By then every cell's outputs are in the notebook (nbclient
#: waits for each cell's idle status), and a chapter writes its files in its cells, so there
#: is nothing for the kernel's exit to do that a reader could miss. The graceful default
#: (nbclient's ``"graceful"``: a shutdown request, then waiting for the process) costs the
#: interpreter's shutdown, whose collections traverse every object of numba, pandas and
#: matplotlib a chapter has loaded (about 1 s of the kernel's CPU after chapter 2,
#: ``benchmarks/bench_kernel_exit.py``), and in ipykernel 7.4 it can hang: the control thread,
#: flushing stdout after the shutdown reply, waits on the IOPub thread the main thread has
#: just stopped, the main thread waits for it, and jupyter_client sends SIGTERM after 2.5 s
#: (seen in 1 of 30 to 2 of 16 shutdowns here, 2026-12-24). nbval stops its kernels the same
#: way (``shutdown_kernel(now=True)``), and the kill reaches the kernel's process group.
SHUTDOWN: str = "immediate"


@contextlib.contextmanager
def kernel_sockets() -> Iterator[Callable[[], dict[str, str]]]:
    """A private folder for kernel sockets, and a function giving each kernel its settings.

    Yields
    ------
    callable
        ``next_kernel() -> dict``: the ``KernelManager`` settings of one more kernel,
        ``{"transport": "ipc", "ip": "<folder>/<n>"}`` (the kernel's sockets are the files
        ``<folder>/<n>-1`` … ``-5``); ``{}`` (TCP) where :data:`UNIX_SOCKETS` is false or
        the temporary folder is too deep for a socket path (:data:`MAX_SOCKET_PATH`). The
        folder and anything left in it are removed when the context ends.

    Examples
    --------
    >>> from suspension_lib.reproduction.kernels import kernel_sockets
    >>> with kernel_sockets() as next_kernel:
    ...     first, second = next_kernel(), next_kernel()
    >>> first["transport"], first["ip"] != second["ip"]
    ('ipc', True)
    >>> import os
    >>> os.path.exists(os.path.dirname(first["ip"]))
    False
    """
    if not UNIX_SOCKETS:
        yield dict
        return
    # An absolute path (a relative one would be resolved against the kernel's working folder,
    # not the client's), and a short one: a Unix socket's path is limited to 108 bytes on
    # Linux, 104 on macOS. Under a temporary folder too deep for that, TCP as before.
    folder = tempfile.mkdtemp(prefix="suspension-kernels-")
    if len(os.fsencode(os.path.join(folder, "999999-5"))) > MAX_SOCKET_PATH:
        os.rmdir(folder)
        yield dict
        return
    counter = itertools.count()
    try:
        yield lambda: {"transport": "ipc", "ip": os.path.join(folder, str(next(counter)))}
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def kernel_config(sockets: dict[str, str] | None = None) -> Any:
    """The traitlets configuration of a chapter kernel started by nbclient (or papermill).

    Parameters
    ----------
    sockets : dict, optional
        One kernel's settings from :func:`kernel_sockets` (default: Jupyter's TCP).

    Returns
    -------
    traitlets.config.Config
        ``KernelManager``: the transport settings and CurveZMQ encryption where the kernel
        supports it (``"auto"``: without keys ipykernel warns on every run that the traffic
        is unencrypted; jupyter_client provisions Curve keys when the kernelspec declares
        support, as ipykernel's does). ``NotebookClient``: the kernel's own log kept to
        critical messages (when papermill tears a kernel down after a failed cell, ipykernel
        may log "KeyboardInterrupt caught in kernel" on the inherited stderr, which would
        break the one-line error of ``suspension run``; a cell's error is in the notebook's
        outputs, not in that log), and the kernel stopped as :data:`SHUTDOWN` says.

    Examples
    --------
    >>> from suspension_lib.reproduction.kernels import kernel_config
    >>> config = kernel_config({"transport": "ipc", "ip": "/tmp/k/0"})
    >>> config.KernelManager.transport, config.KernelManager.transport_encryption
    ('ipc', 'auto')
    >>> config.NotebookClient.shutdown_kernel
    'immediate'
    """
    from traitlets.config import Config

    return Config(
        {
            "KernelManager": {"transport_encryption": "auto", **(sockets or {})},
            "NotebookClient": {
                "extra_arguments": ["--IPKernelApp.log_level=CRITICAL"],
                "shutdown_kernel": SHUTDOWN,
            },
        }
    )
