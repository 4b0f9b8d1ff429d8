#!/usr/bin/python3
"""Writes tests/fuzz/corpus/colr/: the seeds of fuzz_colr, each the COLR and CPAL tables of one of the colour
test fonts in tests/data (made by tests/data/make-color-fonts.py), in fuzz_colr's input format: a 4-byte
big-endian length n, n bytes of COLR, then CPAL. Plain Python; the output is committed."""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "data")
OUT = os.path.join(HERE, "corpus", "colr")


def tables(path):
    data = open(path, "rb").read()
    count = struct.unpack(">H", data[4:6])[0]
    out = {}
    for i in range(count):
        tag, _, offset, length = struct.unpack(">4sIII", data[12 + 16 * i:28 + 16 * i])
        out[tag.decode("latin1")] = data[offset:offset + length]
    return out


def main():
    os.makedirs(OUT, exist_ok=True)
    for name in ("colr-v0.ttf", "colr-v1.ttf", "colr-v1-skew.ttf"):
        t = tables(os.path.join(DATA, name))
        with open(os.path.join(OUT, name.replace(".ttf", ".bin")), "wb") as f:
            f.write(struct.pack(">I", len(t["COLR"])) + t["COLR"] + t["CPAL"])


if __name__ == "__main__":
    main()
