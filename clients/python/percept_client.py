#!/usr/bin/env python3
"""Reads frames from perceptd's Protobuf port (docs/network.md) and prints them.

  percept_client.py [HOST] [--port 5510] [--count 10] [--kinds ball,goal] [--rate HZ] [--json]

Needs Debian's python3-protobuf and percept_pb2.py, which the build makes
from proto/percept.proto next to a copy of this script (build/clients/python).
"""

import argparse
import socket
import sys

from google.protobuf import json_format, text_format

import percept_pb2 as pb


def varint(n):
    """n as a base-128 varint, the length prefix of every message on the stream."""
    out = bytearray()
    while True:
        byte, n = n & 0x7F, n >> 7
        out.append(byte | (0x80 if n else 0))
        if not n:
            return bytes(out)


def send(sock, command):
    data = command.SerializeToString()
    sock.sendall(varint(len(data)) + data)


def read_exactly(stream, n):
    data = stream.read(n)
    if len(data) != n:
        raise EOFError("perceptd closed the connection")
    return data


def receive(stream):
    """The next ServerMessage: a varint length (at most 10 bytes), then the message."""
    length, shift = 0, 0
    for _ in range(10):
        byte = read_exactly(stream, 1)[0]
        length |= (byte & 0x7F) << shift
        shift += 7
        if not byte & 0x80:
            return pb.ServerMessage.FromString(read_exactly(stream, length))
    raise ValueError("bad_length_prefix")


def subscription(args):
    sub = pb.Subscribe(format=pb.PROTOBUF, max_rate_hz=args.rate)
    for name in filter(None, args.kinds.split(",")):
        sub.kinds.append(pb.ObjectKind.Value(name.upper()))
    return pb.ClientCommand(subscribe=sub)


def main():
    parser = argparse.ArgumentParser(description="Prints frames from perceptd's Protobuf port.")
    parser.add_argument("host", nargs="?", default="localhost", help="perceptd's host (default localhost)")
    parser.add_argument("--port", type=int, default=5510, help="its Protobuf port (default 5510)")
    parser.add_argument("--count", type=int, default=10, help="frames to print, then exit (default 10)")
    parser.add_argument("--kinds", default="", help="only these kinds, e.g. ball,goal (default all)")
    parser.add_argument("--rate", type=float, default=0.0, help="at most this many frames a second (default 0: all)")
    parser.add_argument("--json", action="store_true", help="one JSON object a line instead of protobuf text")
    parser.add_argument("--timeout", type=float, default=10.0, help="seconds to wait for any message (default 10)")
    args = parser.parse_args()

    with socket.create_connection((args.host, args.port), timeout=args.timeout) as sock:
        stream = sock.makefile("rb")
        hello = receive(stream)
        if not hello.HasField("hello"):
            sys.exit("percept_client: expected a hello, got " + text_format.MessageToString(hello, as_one_line=True))
        print("hello " + text_format.MessageToString(hello.hello, as_one_line=True), file=sys.stderr)
        send(sock, subscription(args))
        printed = 0
        while printed < args.count:
            message = receive(stream)
            kind = message.WhichOneof("message")
            if kind == "frame":
                frame = message.frame
                if args.json:
                    print(json_format.MessageToJson(frame, indent=None, preserving_proto_field_name=True))
                else:
                    print(text_format.MessageToString(frame, as_one_line=True))
                sys.stdout.flush()
                printed += 1
            elif kind == "error":
                sys.exit("percept_client: error %s: %s" % (message.error.code, message.error.message))


if __name__ == "__main__":
    main()
