"""`twin view --web`: loopback only by default, the ports it is given, one URL, and no server left behind."""

import contextlib
import os
import signal
import socket
import subprocess
import sys
import time

import pytest

from twin.cli.viewing import web_viewer_command, web_viewer_url


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _listening() -> dict[int, str]:
    """Local port → hex address of the TCP sockets listening on this machine (IPv4)."""
    out = {}
    with open("/proc/net/tcp") as fh:
        for line in fh.readlines()[1:]:
            local, state = line.split()[1], line.split()[3]
            if state == "0A":
                address, port = local.split(":")
                out[int(port, 16)] = address
    return out


def test_the_command_and_url():
    command = web_viewer_command(["rerun"], [], bind="127.0.0.1", port=9090, grpc_port=9876, open_browser=False)
    assert command == ["rerun", "--serve-web", "--bind", "127.0.0.1", "--web-viewer-port", "9090", "--port", "9876"]
    assert "--web-viewer" in web_viewer_command(["rerun"], [], bind="::", port=1, grpc_port=2, open_browser=True)
    assert (
        web_viewer_url("127.0.0.1", 9090, 9876)
        == "http://127.0.0.1:9090/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A9876%2Fproxy"
    )


@pytest.mark.parametrize(
    ("options", "message"),
    [
        (["--bind", "nonsense"], "--bind 'nonsense': allowed: an IP address"),
        (["--port", "0"], "--port 0: allowed: 1..65535"),
        (["--port", "9000", "--grpc-port", "9000"], "the same as --grpc-port"),
    ],
)
def test_bad_web_viewer_options_are_one_line(options, message, tmp_path, capsys):
    from twin.cli import main

    (tmp_path / "run.rrd").write_bytes(b"RRF2")  # a recording's header: the options are what is refused
    assert main(["view", "--web", str(tmp_path), *options]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0]


@pytest.mark.skipif(not os.path.exists("/proc/net/tcp"), reason="reads the listening sockets from /proc")
def test_web_viewer_listens_on_loopback_only_and_stops_with_twin(tmp_path):
    import twin

    twin.save(twin.run(twin.load_scenario("paper", {"reference.points": 20})), tmp_path)
    port, grpc = _free_port(), _free_port()
    cmd = [sys.executable, "-m", "twin", "view", "--web", str(tmp_path), "--port", str(port), "--grpc-port", str(grpc)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not {port, grpc} <= set(_listening()):
            time.sleep(0.2)
        sockets = _listening()
        assert sockets.get(port) == sockets.get(grpc) == "0100007F"  # 127.0.0.1, not 0.0.0.0
    finally:
        proc.send_signal(signal.SIGTERM)
        out, _ = proc.communicate(timeout=30)
    assert f"open http://127.0.0.1:{port}/?url=" in out
    time.sleep(0.5)
    assert not {port, grpc} & set(_listening())  # the viewer server stopped with twin


def _refused(argv, fragment, capsys) -> None:
    from twin.cli import main

    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error:") and fragment in err[0], err


@pytest.mark.parametrize("option", ["--port", "--grpc-port"])
def test_a_taken_port_is_refused_before_the_server_starts(option, tmp_path, capsys):
    (tmp_path / "run.rrd").write_bytes(b"RRF2")
    ports = {"--port": _free_port(), "--grpc-port": _free_port()}
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", ports[option]))
        taken.listen()
        argv = [
            "view",
            "--web",
            str(tmp_path),
            "--port",
            str(ports["--port"]),
            "--grpc-port",
            str(ports["--grpc-port"]),
        ]
        _refused(argv, f"{option} {ports[option]}: 127.0.0.1:{ports[option]} cannot be used", capsys)


@pytest.mark.parametrize("web", [True, False])
def test_a_file_that_is_not_a_recording_is_refused(web, tmp_path):
    (tmp_path / "run.rrd").write_bytes(b"garbage, not a Rerun file\n")
    options = ["--web", "--port", str(_free_port()), "--grpc-port", str(_free_port())] if web else []
    cmd = [sys.executable, "-m", "twin", "view", str(tmp_path), *options]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        _, err = proc.communicate(timeout=60)  # a server that started would never end by itself
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)
    lines = err.strip().splitlines()
    assert proc.returncode == 2 and len(lines) == 1, err
    assert f"{tmp_path / 'run.rrd'}: not a Rerun recording" in lines[0]


def test_bind_localhost_is_served_on_127_0_0_1(tmp_path, monkeypatch, capsys):
    from twin.cli import main

    (tmp_path / "run.rrd").write_bytes(b"RRF2")
    served = []
    monkeypatch.setattr("twin.cli.viewing._serve", lambda command: served.append(command) or 0)
    port, grpc = _free_port(), _free_port()
    assert (
        main(["view", "--web", str(tmp_path), "--bind", "localhost", "--port", str(port), "--grpc-port", str(grpc)])
        == 0
    )
    command = served[0]
    assert command[command.index("--bind") + 1] == "127.0.0.1"  # rerun refuses a host name
    assert f"open http://127.0.0.1:{port}/" in capsys.readouterr().out


@pytest.mark.skipif(not os.path.exists("/proc/net/tcp"), reason="reads the listening sockets from /proc")
def test_the_server_dies_with_a_killed_twin(tmp_path):
    import twin

    twin.save(twin.run(twin.load_scenario("paper", {"reference.points": 20})), tmp_path)
    port, grpc = _free_port(), _free_port()
    cmd = [sys.executable, "-m", "twin", "view", "--web", str(tmp_path), "--port", str(port), "--grpc-port", str(grpc)]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not {port, grpc} <= set(_listening()):
            time.sleep(0.2)
        assert {port, grpc} <= set(_listening()), "the server never listened"
    finally:
        proc.kill()  # SIGKILL: twin cannot stop the server itself
        proc.wait(timeout=30)
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and {port, grpc} & set(_listening()):
        time.sleep(0.2)
    assert not {port, grpc} & set(_listening()), "the viewer server outlived twin"
