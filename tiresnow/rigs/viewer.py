"""Opening a run's recording in the rerun viewer, listening on 127.0.0.1 only: the native viewer
where there is a display, else rerun's web viewer with the ssh line that forwards its two ports."""

from __future__ import annotations

import getpass
import os
import signal
import socket
import subprocess
import sys
from pathlib import Path
from urllib.parse import quote

from tiresnow.rigs.rrd import find_rrd

__all__ = ["ViewerError", "has_display", "view", "viewer_command", "web_viewer_url", "ssh_forward_line",
           "LOCALHOST", "DEFAULT_WEB_PORT", "DEFAULT_GRPC_PORT"]


LOCALHOST = "127.0.0.1"
"""The only address the viewers listen on."""

DEFAULT_WEB_PORT = 9090
"""Port of the web viewer's HTTP server (``tiresnow view --web``)."""

DEFAULT_GRPC_PORT = 9876
"""Port of the viewer's gRPC server, which serves the recording to the web page."""


class ViewerError(ValueError):
    """The viewer cannot start (no display, a port in use); the message is one line."""


def has_display() -> bool:
    """Whether a native viewer window can open: always off Linux, else DISPLAY or WAYLAND_DISPLAY set."""
    if not sys.platform.startswith("linux"):
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def _check_port(port: int, what: str) -> int:
    if not isinstance(port, int) or not 1 <= port <= 65535:
        raise ViewerError(f"{what} must be an integer in [1, 65535], got {port!r}")
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        try:
            s.bind((LOCALHOST, port))
        except OSError:
            raise ViewerError(f"{what} {port} on {LOCALHOST} is in use; pick another") from None
    return port


def web_viewer_url(web_port: int = DEFAULT_WEB_PORT, grpc_port: int = DEFAULT_GRPC_PORT) -> str:
    """Address of the web viewer, with the recording's gRPC source in its query."""
    source = quote(f"rerun+http://{LOCALHOST}:{grpc_port}/proxy", safe="")
    return f"http://{LOCALHOST}:{web_port}/?url={source}"


def ssh_forward_line(web_port: int = DEFAULT_WEB_PORT, grpc_port: int = DEFAULT_GRPC_PORT) -> str:
    """The ssh command that forwards both viewer ports from this machine to a workstation."""
    return (f"ssh -N -L {web_port}:{LOCALHOST}:{web_port} -L {grpc_port}:{LOCALHOST}:{grpc_port} "
            f"{getpass.getuser()}@{socket.gethostname()}")


def viewer_command(
    path_or_run_dir: str | Path,
    *,
    web: bool = False,
    web_port: int = DEFAULT_WEB_PORT,
    grpc_port: int = DEFAULT_GRPC_PORT,
) -> list[str]:
    """Command line that opens a recording in the rerun viewer, listening on 127.0.0.1 only.

    The native viewer also starts a gRPC server, which listens on all interfaces (``0.0.0.0``)
    unless given ``--bind``. With ``web=True`` rerun serves its web viewer over HTTP on
    ``web_port`` and the recording over gRPC on ``grpc_port``, both bound to 127.0.0.1.
    """
    rrd = find_rrd(path_or_run_dir)
    cmd = [sys.executable, "-m", "rerun", "--bind", LOCALHOST]
    if web:
        # --web-viewer (not --serve-web, which leaves a recording file unserved); it also tries to
        # open a browser, which on a headless machine simply does not happen
        cmd += ["--web-viewer", "--web-viewer-port", str(web_port), "--port", str(grpc_port)]
    return cmd + [str(rrd)]


def view(
    path_or_run_dir: str | Path,
    *,
    web: bool = False,
    web_port: int = DEFAULT_WEB_PORT,
    grpc_port: int = DEFAULT_GRPC_PORT,
    dry_run: bool = False,
) -> int:
    """Open a run's recording in the rerun viewer (bound to 127.0.0.1).

    Native (``web=False``): needs a display, else :class:`ViewerError` (one line, suggesting
    ``--web``). Web (``web=True``): checks both ports are free on 127.0.0.1, prints the address
    and the ssh port-forward line, and serves until interrupted. Blocks until the viewer exits
    and returns its exit code. With ``dry_run=True`` the command is printed and not run, and 0
    is returned (use :func:`viewer_command` to get the command itself).
    """
    cmd = viewer_command(path_or_run_dir, web=web, web_port=web_port, grpc_port=grpc_port)
    if dry_run:
        print(" ".join(cmd))
        return 0
    if not web:
        if not has_display():
            raise ViewerError("no display (neither DISPLAY nor WAYLAND_DISPLAY is set): "
                              "use `tiresnow view DIR --web` and open it in a browser")
        return subprocess.call(cmd)
    _check_port(web_port, "--port")
    _check_port(grpc_port, "--grpc-port")
    if web_port == grpc_port:
        raise ViewerError(f"--port and --grpc-port must differ, both are {web_port}")
    print(f"serving {cmd[-1]} on {LOCALHOST} only (Ctrl-C stops it); open\n"
          f"  {web_viewer_url(web_port, grpc_port)}\n"
          f"from another machine, forward both ports first, then open the same address there:\n"
          f"  {ssh_forward_line(web_port, grpc_port)}", flush=True)
    # its own process group: `python -m rerun` runs the viewer binary as a child, and both go
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, start_new_session=True)

    def stop(signum, frame):
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGTERM, stop)  # a SIGTERM stops the server too, no orphan
    try:
        return proc.wait()
    except KeyboardInterrupt:
        return 0
    finally:
        signal.signal(signal.SIGTERM, previous)
        for sig in (signal.SIGTERM, signal.SIGKILL):
            try:
                os.killpg(proc.pid, sig)
            except ProcessLookupError:
                break
            try:
                proc.wait(10)
                break
            except subprocess.TimeoutExpired:
                continue
