#!/usr/bin/env python3
"""A UDP ping between two processes on loopback, one datagram every --gap seconds: how long each takes
from send to receipt. Run alone, beside a load of its own (--load), or beside bench_latency, it tells a
pause of the whole machine from a delay in the DDS programs (README "Performance", the 1-device tail).
Standard library only."""
import argparse
import mmap
import os
import socket
import time


def load(kind, seconds):
    end = time.time() + seconds
    while time.time() < end:
        if kind == "page-faults":  # 200 maps a second, two pages touched in each
            m = mmap.mmap(-1, 65536)
            m[0:1] = b"x"
            m[4096:4097] = b"x"
            m.close()
            time.sleep(0.005)
        elif kind == "busy":
            pass
        elif kind == "duty":  # 0.5 ms busy in every 5.5 ms
            start = time.perf_counter()
            while time.perf_counter() - start < 0.0005:
                pass
            time.sleep(0.005)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--rounds", type=int, default=600)
    parser.add_argument("--gap", type=float, default=0.033, help="seconds between datagrams")
    parser.add_argument("--load", choices=["none", "page-faults", "busy", "duty"], default="none")
    args = parser.parse_args()
    receiver = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    receiver.bind(("127.0.0.1", 0))
    port = receiver.getsockname()[1]
    children = []
    if args.load != "none":
        pid = os.fork()
        if pid == 0:
            load(args.load, args.rounds * args.gap + 2)
            os._exit(0)
        children.append(pid)
    pid = os.fork()
    if pid == 0:
        sender = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        for _ in range(args.rounds):
            time.sleep(args.gap)
            sender.sendto(repr(time.time()).encode().ljust(1000), ("127.0.0.1", port))
        os._exit(0)
    children.append(pid)
    ms = []
    for _ in range(args.rounds):
        data, _ = receiver.recvfrom(2000)
        ms.append((time.time() - float(data.split()[0])) * 1e3)
    for child in children:
        os.waitpid(child, 0)
    ms.sort()
    n = len(ms)
    print("udp ping, load %s, %d rounds every %.3f s: p50 %.3f p90 %.3f p99 %.3f max %.3f ms"
          % (args.load, n, args.gap, ms[n // 2], ms[int(0.9 * n)], ms[int(0.99 * n)], ms[-1]))


if __name__ == "__main__":
    main()
