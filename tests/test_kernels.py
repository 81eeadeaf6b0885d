"""Chapter kernels talk over Unix-domain sockets, not TCP ports another process can take, and
are killed once their notebook has run (suspension_lib.reproduction.kernels): the pipeline's
(papermill), nbval's under this suite's conftest, and a kernel started with the library's
settings."""

from __future__ import annotations

import json
import os
from pathlib import Path

import nbformat
import pytest

from suspension_lib.reproduction import chapters, kernels, pipeline

pytestmark = pytest.mark.skipif(not kernels.UNIX_SOCKETS, reason="Unix sockets: POSIX only")

#: A cell that prints the connection the kernel it runs in was started with.
_CONNECTION = (
    "import json, ipykernel.connect\n"
    "info = json.loads(ipykernel.connect.get_connection_info())\n"
    "print(json.dumps({'transport': info['transport'], 'ip': info['ip']}))"
)


def test_a_kernel_with_the_library_settings_uses_unix_sockets_and_leaves_nothing():
    import nbclient

    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(_CONNECTION)])
    with kernels.kernel_sockets() as next_kernel:
        settings = next_kernel()
        folder = Path(settings["ip"]).parent
        client = nbclient.NotebookClient(
            nb, kernel_name="python3", timeout=120, config=kernels.kernel_config(settings)
        )
        client.execute()
        seen = json.loads(nb.cells[0].outputs[0]["text"])
        assert seen == {"transport": "ipc", "ip": settings["ip"]}
        assert list(folder.iterdir()) == []  # the kernel's socket files went with it
    assert not folder.exists()


def test_nbval_kernels_use_unix_sockets():
    """The conftest's replacement of nbval's kernel manager (what the book's notebooks run in
    under ``make test``)."""
    from nbval.kernel import start_new_kernel

    with open(os.devnull, "w") as devnull:
        km, kc = start_new_kernel(kernel_name="python3", stderr=devnull)
    try:
        assert km.transport == "ipc"
        assert os.path.isabs(km.ip) and Path(km.ip).parent.name.startswith("suspension-kernels-")
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)


def test_a_chapter_run_starts_its_kernel_with_unix_sockets(tmp_path, monkeypatch):
    """papermill is given the library's kernel settings (its own run is checked by the
    chapter-run tests); the sockets' folder is gone when the run ends."""
    import papermill

    seen = {}

    def execute_notebook(source, output, **kwargs):
        seen.update(kwargs["config"].KernelManager)
        seen["folder_during_run"] = Path(seen["ip"]).parent.is_dir()
        nbformat.write(nbformat.read(source, as_version=4), output)

    monkeypatch.setattr(papermill, "execute_notebook", execute_notebook)
    pipeline.execute_chapter(chapters.get("ch2"), tmp_path / "ch2.ipynb", {})
    assert seen["transport"] == "ipc" and seen["folder_during_run"]
    assert not Path(seen["ip"]).parent.exists()


def test_a_temporary_folder_too_deep_for_a_socket_path_keeps_tcp(tmp_path, monkeypatch):
    import tempfile

    deep = tmp_path / ("d" * 60) / ("e" * 60)
    deep.mkdir(parents=True)
    monkeypatch.setattr(tempfile, "tempdir", str(deep))
    with kernels.kernel_sockets() as next_kernel:
        assert next_kernel() == {}
    assert list(deep.iterdir()) == []  # its folder was not left behind


#: A cell that registers an exit handler writing a file: it runs only if the kernel's
#: interpreter exits normally (a graceful shutdown), not if the kernel is killed.
_AT_EXIT = "import atexit\natexit.register(lambda: open({marker!r}, 'w').close())"


def _run_and_stop(tmp_path, shutdown: str | None) -> bool:
    """Run :data:`_AT_EXIT` in a kernel configured as the pipeline's (``shutdown``, if given,
    replacing its way of stopping the kernel); whether the kernel's exit handlers ran."""
    import nbclient

    tmp_path.mkdir()
    marker = tmp_path / "exited"
    nb = nbformat.v4.new_notebook(
        cells=[nbformat.v4.new_code_cell(_AT_EXIT.format(marker=str(marker)))]
    )
    with kernels.kernel_sockets() as next_kernel:
        config = kernels.kernel_config(next_kernel())
        if shutdown is not None:
            config.NotebookClient.shutdown_kernel = shutdown
        # execute() returns when the kernel's process has ended (killed, or exited: nbclient
        # waits for a graceful exit), so the file is there by then or never.
        nbclient.NotebookClient(nb, kernel_name="python3", timeout=120, config=config).execute()
    return marker.exists()


def test_chapter_kernels_are_stopped_without_their_exit(tmp_path):
    """The pipeline's kernels are killed once their notebook has run (``kernels.SHUTDOWN``):
    their exit handlers do not run; with nbclient's graceful default they do (the control:
    the test can tell the two apart)."""
    assert kernels.kernel_config().NotebookClient.shutdown_kernel == kernels.SHUTDOWN
    assert not _run_and_stop(tmp_path / "ours", None)
    assert _run_and_stop(tmp_path / "graceful", "graceful")
