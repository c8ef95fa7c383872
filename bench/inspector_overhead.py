#!/usr/bin/env python3
"""The inspector's cost (issue 16): the token ring (bench/programs/ring, 500 agents,
500,000 hops) with `--inspect` off, and on with a browser-like client connected that reads
every snapshot (the MAS view, and optionally one agent's mind). Prints a Markdown table of
the medians; docs/performance.md ("Inspector overhead") records it. Timing is not asserted.

  bench/inspector_overhead.py [--build-dir build] [--runs 7] [--threads 2] [--mind]
"""
from __future__ import annotations

import argparse
import base64
import os
import socket
import statistics
import subprocess
import sys
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def ws_frame(text: str) -> bytes:
    """A masked text frame (clients must mask)."""
    data = text.encode()
    mask = os.urandom(4)
    header = bytes([0x81])
    if len(data) < 126:
        header += bytes([0x80 | len(data)])
    else:
        header += bytes([0x80 | 126]) + len(data).to_bytes(2, "big")
    return header + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data))


class Client(threading.Thread):
    """Connects to ws://127.0.0.1:PORT/ws once the server is up and reads until it closes."""

    def __init__(self, port: int, view: str | None, agent: str) -> None:
        super().__init__(daemon=True)
        self.port, self.view, self.agent = port, view, agent
        self.bytes = 0
        self.connected = threading.Event()

    def run(self) -> None:
        deadline = time.time() + 10
        while time.time() < deadline:
            try:
                sock = socket.create_connection(("127.0.0.1", self.port))
                break
            except OSError:
                time.sleep(0.002)
        else:
            return
        key = base64.b64encode(os.urandom(16)).decode()
        sock.sendall((f"GET /ws HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                      f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n").encode())
        if self.view:
            sock.sendall(ws_frame(f'{{"view":"{self.view}","agent":"{self.agent}"}}'))
        self.connected.set()
        try:
            while True:
                chunk = sock.recv(1 << 16)
                if not chunk:
                    break
                self.bytes += len(chunk)
        except OSError:
            pass


def run_once(teamd: Path, mas2j: Path, threads: int, inspect: bool, view: str | None) -> tuple[float, int]:
    cmd = [str(teamd), str(mas2j), "--threads", str(threads), "--max-time", "120"]
    client = None
    if inspect:
        port = free_port()
        cmd += ["--inspect", f"127.0.0.1:{port}"]
        if view != "none":
            client = Client(port, None if view == "mas" else view, "ring1")
            client.start()
    start = time.perf_counter()
    result = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - start
    if result.returncode != 0 or "token reached 0" not in result.stdout:
        sys.exit(f"inspector_overhead: the ring failed ({result.returncode}): {result.stderr[-500:]}")
    if client:
        client.join(timeout=2)
        if not client.connected.is_set():
            sys.exit("inspector_overhead: the client never connected")
    return wall, client.bytes if client else 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build-dir", default=str(ROOT / "build"))
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--mind", action="store_true", help="also a run whose client watches ring1's mind")
    args = ap.parse_args()
    teamd = Path(args.build_dir) / "cli" / "teamd"
    mas2j = ROOT / "bench" / "programs" / "ring" / "ring.mas2j"
    setups = [("off", False, None), ("on, no client", True, "none"), ("on, a client on the MAS view", True, "mas")]
    if args.mind:
        setups.append(("on, ring1's mind", True, "mind"))
    walls: dict[str, list[float]] = {name: [] for name, _, _ in setups}
    received: dict[str, int] = {name: 0 for name, _, _ in setups}
    for _ in range(args.runs):  # interleaved: a load change hits every setup alike
        for name, inspect, view in setups:
            wall, got = run_once(teamd, mas2j, args.threads, inspect, view)
            walls[name].append(wall)
            received[name] = max(received[name], got)
    off = statistics.median(walls["off"])
    load = " ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"token ring, 500 agents, 500,000 hops, --threads {args.threads}, {args.runs} runs each "
          f"(interleaved), load average after: {load}\n")
    print("| inspector | wall median | min | max | vs off | bytes the client read |")
    print("|---|---|---|---|---|---|")
    for name, _, _ in setups:
        w = walls[name]
        m = statistics.median(w)
        print(f"| {name} | {m:.3f} s | {min(w):.3f} s | {max(w):.3f} s | {100 * (m / off - 1):+.1f} % | "
              f"{received[name]:,} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
