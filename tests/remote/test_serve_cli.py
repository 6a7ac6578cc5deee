#!/usr/bin/python3
"""`leme-cli serve` as the issue names it (issue 19), from outside, with the standard library
only: `leme-cli serve SCENARIO --listen 127.0.0.1:PORT --token-file FILE` serves the browser
client at http://127.0.0.1:PORT/ (reference: remote/web/index.html, byte for byte) and the
WebSocket at ws://127.0.0.1:PORT/ws; a connection without the token is closed (HTTP 401 for a
wrong ?token=, close code 1008 for a hello without one); with it, a command is applied and,
after SIGTERM, --write-journal holds it with its sender, and `leme-cli run --journal` accepts
that journal.

usage: test_serve_cli.py LEME_CLI SOURCE_DIR"""

import base64
import json
import os
import re
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import urllib.request


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class WebSocket:
    """The least of RFC 6455 a test needs: the handshake, masked text frames out, frames in."""

    def __init__(self, port, query=""):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=10)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall((f"GET /ws{query} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n"
                           "Upgrade: websocket\r\nConnection: Upgrade\r\n"
                           f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n")
                          .encode())
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(1)
            if not chunk:
                break
            head += chunk
        self.status = int(head.split(b" ")[1]) if head else 0

    def send(self, message):
        data = json.dumps(message).encode()
        mask = os.urandom(4)
        n = len(data)
        header = bytes([0x81]) + (bytes([0x80 | n]) if n < 126
                                  else bytes([0x80 | 126]) + struct.pack(">H", n))
        self.sock.sendall(header + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))

    def _read(self, n):
        data = b""
        while len(data) < n:
            chunk = self.sock.recv(n - len(data))
            if not chunk:
                raise EOFError
            data += chunk
        return data

    def receive(self):
        """(opcode, payload): 1 and a dict for text, 8 and the close code for a close."""
        first, second = self._read(2)
        n = second & 0x7F
        if n == 126:
            n = struct.unpack(">H", self._read(2))[0]
        elif n == 127:
            n = struct.unpack(">Q", self._read(8))[0]
        payload = self._read(n)
        opcode = first & 0x0F
        if opcode == 8:
            return 8, struct.unpack(">H", payload[:2])[0] if len(payload) >= 2 else None
        return opcode, json.loads(payload) if opcode == 1 else payload

    def receive_type(self, wanted):
        while True:
            opcode, message = self.receive()
            if opcode == 8:
                raise AssertionError(f"closed ({message}) waiting for {wanted}")
            if opcode == 1 and message["type"] == wanted:
                return message


def check(condition, what):
    if not condition:
        raise AssertionError(what)


def main():
    cli, source = sys.argv[1], sys.argv[2]
    work = tempfile.mkdtemp(prefix="leme-serve-")
    token_file = os.path.join(work, "token")
    journal = os.path.join(work, "remote.journal")
    port = free_port()
    scenario = os.path.join(source, "scenarios/baseline")
    server = subprocess.Popen([cli, "serve", scenario, "--listen", f"127.0.0.1:{port}",
                               "--token-file", token_file, "--write-journal", journal],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        banner = server.stdout.readline()
        check(f"http://127.0.0.1:{port}/?token=" in banner, "banner: " + banner)
        token = open(token_file).read().strip()
        check(os.stat(token_file).st_mode & 0o777 == 0o600, "the token file is not 0600")
        check(re.fullmatch(r"[0-9a-f]{64}", token), "token: " + token)

        page = urllib.request.urlopen(f"http://127.0.0.1:{port}/").read()
        with open(os.path.join(source, "remote/web/index.html"), "rb") as f:
            check(page == f.read(), "GET / is not remote/web/index.html")

        check(WebSocket(port, "?token=wrong-wrong-wrong-wrong").status == 401,
              "a wrong ?token= was not refused with 401")
        anonymous = WebSocket(port)
        check(anonymous.status == 101, "no handshake without a token in the query")
        anonymous.send({"type": "hello", "protocol": 1, "name": "nobody"})
        opcode, code = anonymous.receive()
        check(opcode == 8 and code == 1008, f"a hello without the token: {opcode} {code}")

        client = WebSocket(port, "?token=" + token)
        client.send({"type": "hello", "protocol": 1, "name": "script"})
        check(client.receive_type("welcome")["name"] == "script", "no welcome")
        client.send({"type": "steer", "id": 1,
                     "command": "set SunIrradiance.SunIrr_P_SolarConstant 1250"})
        answer = client.receive_type("answer")
        check(answer["ok"], "set refused: " + str(answer))
        client.send({"type": "subscribe", "id": 2,
                     "fields": ["SunIrradiance.SunIrr_P_SolarConstant"], "rate": 30})
        frame = client.receive_type("frame")
        check(frame["values"]["SunIrradiance.SunIrr_P_SolarConstant"] == 1250, str(frame))

        server.send_signal(signal.SIGTERM)
        check(server.wait(20) == 0, "serve did not exit 0: " + server.stderr.read())
        text = open(journal).read()
        check("set      SunIrradiance.SunIrr_P_SolarConstant 1250  # by remote:script" in text,
              "journal:\n" + text)
        run = subprocess.run([cli, "run", scenario, "--journal", journal, "--until", "1",
                              "--print-final", "SunIrradiance.SunIrr_P_SolarConstant"],
                             capture_output=True, text=True, timeout=120)
        check(run.returncode == 0 and run.stdout ==
              "SunIrradiance.SunIrr_P_SolarConstant = 1250\n", run.stdout + run.stderr)
        print("ok: serve, page, token refusals, a command journaled with its sender, replayed")
        return 0
    finally:
        if server.poll() is None:
            server.kill()
            server.wait()
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
