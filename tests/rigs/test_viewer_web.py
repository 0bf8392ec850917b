"""Headless viewing: `tiresnow view DIR --web` serves rerun's web viewer on 127.0.0.1 only,
prints the address and the ssh line, and (where headless Chromium exists) the page shows the
recording; `tiresnow view` without a display says so in one line."""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import numpy as np
import pytest

from tiresnow import cli
from tiresnow.rigs.recording import RunRecorder
from tiresnow.rigs.viewer import web_viewer_url


def _recording(run_dir: Path, *, lift_m=0.0, n=400, frames=3) -> Path:
    """A small run: a grid of grains lifted by lift_m (coloured by vertical displacement)."""
    g = np.stack(np.meshgrid(np.linspace(-0.3, 0.3, 20), np.linspace(-0.2, 0.2, n // 20), [0.0]), -1)
    p0 = g.reshape(-1, 3)
    path = run_dir / "recording.rrd"
    with RunRecorder(path, frame_interval_s=0.01, reference_positions=p0) as rec:
        for k in range(frames):
            t = 0.01 * k
            rec.log_particles(t, p0 + [0.0, 0.0, lift_m * k / max(frames - 1, 1)], 0.012)
            rec.log_scalars(t, {"sinkage_m": 0.001 * k})
    return path


def _free_ports(k):
    socks = [socket.socket() for _ in range(k)]
    for s in socks:
        s.bind(("127.0.0.1", 0))
    ports = [s.getsockname()[1] for s in socks]
    for s in socks:
        s.close()
    return ports


def test_view_without_a_display_says_so_in_one_line(tmp_path, monkeypatch, capsys):
    _recording(tmp_path)
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    monkeypatch.setattr(sys, "platform", "linux")

    def no_viewer(*a, **k):
        raise AssertionError("a viewer was started without a display")

    monkeypatch.setattr(subprocess, "call", no_viewer)
    assert cli.main(["view", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no display" in err and "--web" in err


@pytest.mark.parametrize("args, word", [(["--port", "0"], "--port"), (["--grpc-port", "70000"], "--grpc-port"),
                                        (["--port", "x"], "--port")])
def test_view_rejects_bad_ports_in_one_line(tmp_path, capsys, args, word):
    with pytest.raises(SystemExit) as e:
        cli.main(["view", str(tmp_path), "--web", *args])
    assert e.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and word in err and "[1, 65535]" in err


def test_view_refuses_a_port_in_use(tmp_path, capsys):
    _recording(tmp_path)
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        assert cli.main(["view", str(tmp_path), "--web", "--port", str(port)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"--port {port}" in err and "in use" in err


def _listening(pids):
    """(ip, port) of every listening TCP socket of the given processes."""
    import psutil

    out = set()
    for pid in pids:
        try:
            conns = psutil.Process(pid).net_connections(kind="inet")
        except (psutil.NoSuchProcess, psutil.AccessDenied):
            continue
        out |= {(c.laddr.ip, c.laddr.port) for c in conns if c.status == psutil.CONN_LISTEN}
    return out


def _proc_net_listeners(ports):
    """Local addresses (hex, as the kernel writes them) of LISTEN sockets on ``ports``, from
    /proc/net/tcp and tcp6: the kernel's view, independent of psutil."""
    found = []
    for name in ("tcp", "tcp6"):
        f = Path("/proc/net") / name
        if not f.exists():
            continue
        for line in f.read_text().splitlines()[1:]:
            local, state = line.split()[1], line.split()[3]
            addr, port = local.rsplit(":", 1)
            if state == "0A" and int(port, 16) in ports:  # 0A = LISTEN
                found.append((name, addr, int(port, 16)))
    return found


class WebViewer:
    """`tiresnow view DIR --web` in its own process group, stopped on exit."""

    def __init__(self, run_dir, web_port, grpc_port):
        self.ports = (web_port, grpc_port)
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "tiresnow.cli", "view", str(run_dir), "--web",
             "--port", str(web_port), "--grpc-port", str(grpc_port)],
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, start_new_session=True)
        self.banner = "".join(self.proc.stdout.readline() for _ in range(4))
        deadline = time.monotonic() + 60
        while True:
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{web_port}/", timeout=2) as r:
                    self.page = r.read().decode(errors="replace")
                break
            except OSError:
                if time.monotonic() > deadline or self.proc.poll() is not None:
                    self.close()
                    raise AssertionError(f"web viewer did not come up: {self.banner}")
                time.sleep(0.5)

    def pids(self):
        import psutil

        p = psutil.Process(self.proc.pid)
        return [p.pid] + [c.pid for c in p.children(recursive=True)]

    def close(self):
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGTERM)
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc/net")
def test_web_viewer_listens_on_127_0_0_1_only_and_prints_the_ssh_line(tmp_path):
    pytest.importorskip("psutil")
    _recording(tmp_path)
    web_port, grpc_port = _free_ports(2)
    with WebViewer(tmp_path, web_port, grpc_port) as v:
        assert "<html" in v.page.lower()
        pids = v.pids()
        listening = _listening(pids)
        kernel = _proc_net_listeners({web_port, grpc_port})
    import psutil

    time.sleep(1)
    alive = [p for p in pids if psutil.pid_exists(p) and psutil.Process(p).status() != psutil.STATUS_ZOMBIE]
    assert not alive, f"viewer processes left after SIGTERM: {alive}"  # rerun runs in its own group
    assert {(a, p) for a, p in listening} >= {("127.0.0.1", web_port), ("127.0.0.1", grpc_port)}, listening
    assert all(ip == "127.0.0.1" for ip, _ in listening), f"listening elsewhere: {listening}"
    # the kernel's table: every listener on the two ports is 127.0.0.1 (0100007F), none on tcp6
    assert kernel and all(name == "tcp" and addr == "0100007F" for name, addr, _ in kernel), kernel
    assert web_viewer_url(web_port, grpc_port) in v.banner
    assert f"ssh -N -L {web_port}:127.0.0.1:{web_port} -L {grpc_port}:127.0.0.1:{grpc_port}" in v.banner


def _chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if shutil.which(name):
            return shutil.which(name)
    return None


@pytest.mark.skipif(_chromium() is None, reason="no headless Chromium (Debian: apt-get install chromium)")
@pytest.mark.skipif(os.environ.get("TIRESNOW_BROWSER_TEST") != "1",
                    reason="opt-in (TIRESNOW_BROWSER_TEST=1): software WebGL in a loaded CI machine "
                           "missed its drawing deadline in 2 of 5 runs")
def test_headless_chromium_shows_the_recording(tmp_path):
    """The page loads, fetches the recording from the gRPC server and draws it: grains lifted
    1 m are clipped to the colour map's top end (coolwarm red). Without the recording the page
    has no red: the welcome screen (rerun --serve-web, which left the file unserved) and the
    same page with unmoved grains (coolwarm's grey middle) both measured 0 red pixels, against
    ~59 000 here (2026-12-16), so the check fails when the recording does not appear."""
    from matplotlib.image import imread

    def red_pixels(lift, name, attempts=3):
        run = tmp_path / name
        _recording(run, lift_m=lift)
        web_port, grpc_port = _free_ports(2)
        shot = tmp_path / f"{name}.png"
        red = 0
        with WebViewer(run, web_port, grpc_port):
            # a loaded machine can take the screenshot before the page has drawn: up to 3 tries
            for attempt in range(attempts):
                shot.unlink(missing_ok=True)
                subprocess.run(
                    [_chromium(), "--headless", "--no-sandbox", "--enable-unsafe-swiftshader",
                     "--use-angle=swiftshader", "--use-gl=angle", "--ignore-gpu-blocklist",
                     "--window-size=1280,800", f"--virtual-time-budget={60000 * (attempt + 1)}",
                     f"--screenshot={shot}", web_viewer_url(web_port, grpc_port) + "&renderer=webgl"],
                    capture_output=True, timeout=240, check=False)
                assert shot.is_file(), "Chromium wrote no screenshot"
                rgb = imread(shot)[..., :3] * 255.0
                r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
                red = int(np.count_nonzero((r > 110) & (g < 70) & (b < 90)))
                if red > 2000:
                    break
        return red

    lifted = red_pixels(1.0, "lifted")
    assert lifted > 2000, f"{lifted} red pixels: the recording did not appear"
