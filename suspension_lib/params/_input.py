"""Bad input: the error every input check raises, and reading a user's file (one clear error for
anything that is not a UTF-8 text file)."""

from __future__ import annotations

import os
import stat
from pathlib import Path


class ParameterError(ValueError):
    """Invalid parameter input. The message names the key and the rule broken.

    Examples
    --------
    >>> from suspension_lib import params
    >>> params.load("optx")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...ParameterError: optx: unknown parameter set; bundled ...
    >>> isinstance(params.ParameterError("x"), ValueError)
    True
    """


def check_output_file(path: str | Path, what: str = "--out", force: bool = True) -> Path:
    """Refuse an output file that cannot be written, before any work is done.

    Parameters
    ----------
    path : str or Path
        The file to write.
    what : str
        The option that names it, for the message.
    force : bool
        Whether an existing file may be replaced.

    Raises
    ------
    ParameterError
        The target is a folder, exists (unless ``force``), or its folder is missing or not
        writable.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> check_output_file(folder / "out.csv").name
    'out.csv'
    >>> check_output_file(folder)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    suspension_lib...ParameterError: ...: --out is a folder; give a file name
    """
    target = Path(path)
    if target.is_dir():
        raise ParameterError(f"{path}: {what} is a folder; give a file name")
    if target.exists() and not force:
        raise ParameterError(f"{path}: exists; choose another name or pass --force")
    folder = target.parent if str(target.parent) else Path(".")
    if not folder.is_dir():
        raise ParameterError(f"{path}: the folder {folder} of {what} does not exist")
    reason = unwritable_folder(folder)
    if reason:
        raise ParameterError(f"{path}: cannot write there ({reason}); give another {what}")
    return target


def unwritable_folder(folder: str | Path) -> str | None:
    """Why a file cannot be created in an existing folder, or ``None`` when it can.

    ``os.access`` answers "writable" to root for any folder, ``/proc`` included, so the
    folder is probed by creating (and removing) an empty file in it.

    Parameters
    ----------
    folder : str or Path
        An existing folder.

    Returns
    -------
    str or None
        The operating system's reason, e.g. ``"No such file or directory"``.

    Examples
    --------
    >>> import tempfile
    >>> unwritable_folder(tempfile.mkdtemp()) is None
    True
    >>> unwritable_folder("/proc/self")  # doctest: +ELLIPSIS
    '...'
    """
    import tempfile

    if not os.access(folder, os.W_OK | os.X_OK):
        return "permission denied"
    try:
        with tempfile.NamedTemporaryFile(dir=folder, prefix=".suspension-probe-"):
            pass
    except OSError as exc:
        return exc.strerror or type(exc).__name__
    return None


def read_text_file(path: str | Path, what: str = "parameter file") -> str:
    """The text of a regular UTF-8 file, or a one-line :class:`ParameterError` saying why not.

    Parameters
    ----------
    path : str or Path
        The file.
    what : str
        What the file should be, for the message (``"parameter file"``, ``"spectrum file"``).

    Raises
    ------
    ParameterError
        ``<path>: not found``, ``is a folder``, ``is not a regular file`` (``/dev/null``, a
        pipe), ``is not a UTF-8 text file`` (binary content), or not readable.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (folder / "bin.yaml").write_bytes(b"\\x89PNG\\x00\\xff")
    >>> try:
    ...     read_text_file(folder / "bin.yaml")
    ... except ParameterError as exc:
    ...     print(str(exc).split(": ", 1)[1])
    not a UTF-8 text file (binary content?); a parameter file is YAML text
    """
    path = Path(path)
    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        raise ParameterError(f"{path}: {what} not found") from None
    except OSError as exc:
        raise ParameterError(f"{path}: cannot read the {what} ({exc.strerror})") from None
    if stat.S_ISDIR(mode):
        raise ParameterError(f"{path}: is a folder, not a {what}")
    if not stat.S_ISREG(mode):
        raise ParameterError(f"{path}: not a regular file; a {what} must be a file on disk")
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise ParameterError(f"{path}: cannot read the {what} ({exc.strerror})") from None
    if b"\x00" in data:
        raise ParameterError(
            f"{path}: not a UTF-8 text file (binary content?); a {what} is "
            f"{'YAML' if 'parameter' in what else 'CSV'} text"
        )
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        raise ParameterError(
            f"{path}: not a UTF-8 text file (binary content?); a {what} is "
            f"{'YAML' if 'parameter' in what else 'CSV'} text"
        ) from None
