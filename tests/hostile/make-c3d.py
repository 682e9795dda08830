#!/usr/bin/env python3
"""Writes the C3D files of the hostile-input corpus (tests/data/hostile/c3d/): malformed headers,
parameter sections and data, each refused with a message naming the file and the byte, plus a few
odd but valid files that must read. The files are committed (a few KB each); run this again after
changing it:

    tests/hostile/make-c3d.py tests/data/hostile/c3d

Written from the C3D format description (c3d.org), independently of the reader. make-corpus.sh
adds the large ones (a 1.2-million-frame declaration, a sparse 300 MB file, FIFOs, /dev/zero).
"""
import math
import os
import random
import struct
import sys


def u16(v, big=False):
    return struct.pack('>H' if big else '<H', v & 0xFFFF)


def f32(v, cpu=84):
    if cpu == 86:
        return struct.pack('>f', v)
    if cpu == 85:  # VAX F: IEEE x 4 with the 16-bit words swapped
        if v == 0:
            return b'\0\0\0\0'
        b = struct.pack('<f', v * 4.0)
        return b[2:4] + b[0:2]
    return struct.pack('<f', v)


class C3d:
    """A small C3D file: Intel, DEC or SGI/MIPS; float or int16 storage."""

    def __init__(self, cpu=84, floats=True, points=3, frames=4, rate=100.0):
        self.cpu, self.floats, self.big = cpu, floats, cpu == 86
        self.labels = ['LHEE', 'LTOE', 'RHEE'][:points] + ['M%d' % i for i in range(3, points)]
        self.frames = frames
        self.rate = rate
        self.scale = -0.1 if floats else 0.1
        self.first = 1
        self.params = []  # (group id, name, type, dims, data bytes), after the POINT ones
        self.early = []  # the same, before them
        self.groups = [(1, 'POINT')]
        self.data = None  # raw data section; default: a walking marker set
        self.standard = {'USED': None, 'FRAMES': None, 'SCALE': None, 'RATE': None,
                         'DATA_START': None, 'LABELS': None, 'UNITS': None}
        self.header_points = None
        self.header_analog = 0
        self.extra_offsets = {}  # record name -> offset value to write instead

    def i16(self, v):
        return u16(v, self.big)

    def f(self, v):
        return f32(v, self.cpu)

    def param(self, gid, name, typ, dims, data):
        self.params.append((gid, name, typ, dims, data))

    def text(self, gid, name, value):
        self.param(gid, name, -1, [len(value)], value)

    def texts(self, gid, name, values, width):
        self.param(gid, name, -1, [width, len(values)],
                   b''.join(v[:width].ljust(width, b' ') for v in values))

    def default_data(self):
        out = b''
        for f in range(self.frames):
            for p in range(len(self.labels)):
                x, y, z = 100.0 * (p + 1) + f, 200.0 + 10 * p, 900.0 - 50 * p
                if self.floats:
                    out += self.f(x) + self.f(y) + self.f(z) + self.f(0.0)
                else:
                    out += b''.join(self.i16(int(round(c / 0.1))) for c in (x, y, z)) + self.i16(0)
        return out

    def section(self, data_start):
        std = []
        n = len(self.labels)
        width = max([4] + [len(l) for l in self.labels])
        defaults = {
            'USED': (2, [], self.i16(n)),
            'FRAMES': (2, [], self.i16(self.frames)),
            'SCALE': (4, [], self.f(self.scale)),
            'RATE': (4, [], self.f(self.rate)),
            'DATA_START': (2, [], self.i16(data_start)),
            'LABELS': (-1, [width, n], b''.join(l.encode('latin-1').ljust(width, b' ')
                                                 for l in self.labels)),
            'UNITS': (-1, [2], b'mm'),
        }
        for name, value in defaults.items():
            given = self.standard[name]
            if given == 'omit':
                continue
            typ, dims, data = given if given is not None else value
            std.append((1, name, typ, dims, data))
        records = [(-gid, name, None, None, None) for gid, name in self.groups]
        records += self.early + std + self.params
        out = bytearray(b'\x01\x50\x00' + bytes([self.cpu]))
        for i, (gid, name, typ, dims, data) in enumerate(records):
            nm = name.encode('latin-1') if isinstance(name, str) else name
            body = b''
            if gid > 0:
                body += struct.pack('b', typ) + bytes([len(dims)]) + bytes(dims) + data
            body += b'\x00'  # no description
            offset = 0 if i + 1 == len(records) else len(body) + 2
            offset = self.extra_offsets.get(name, offset)
            out += struct.pack('b', len(nm)) + struct.pack('b', gid) + nm
            out += struct.pack('>h' if self.big else '<h', offset) + body
        out += b'\x00\x00'
        out += b'\x00' * (-len(out) % 512)
        out[2] = len(out) // 512
        return bytes(out)

    def bytes(self):
        section = self.section(0)
        data_start = 2 + len(section) // 512
        section = self.section(data_start)
        header = bytearray(512)
        header[0], header[1] = 2, 0x50
        n = len(self.labels) if self.header_points is None else self.header_points
        header[2:4] = self.i16(n)
        header[4:6] = self.i16(self.header_analog)
        header[6:8] = self.i16(self.first)
        header[8:10] = self.i16(self.first + self.frames - 1)
        header[12:16] = self.f(self.scale)
        header[16:18] = self.i16(data_start)
        header[20:24] = self.f(self.rate)
        data = self.data if self.data is not None else self.default_data()
        out = bytes(header) + section + data
        return out + b'\x00' * (-len(out) % 512)


def write(folder, name, content):
    with open(os.path.join(folder, name), 'wb') as f:
        f.write(content)


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else 'tests/data/hostile/c3d'
    os.makedirs(folder, exist_ok=True)
    good = C3d().bytes()
    files = {}
    files['c01-empty.c3d'] = b''
    files['c02-header-only.c3d'] = good[:512]
    bad = bytearray(good); bad[1] = 0x51
    files['c03-not-the-c3d-key.c3d'] = bytes(bad)
    bad = bytearray(good); bad[512 + 3] = 99
    files['c04-processor-99.c3d'] = bytes(bad)
    bad = bytearray(good); bad[0] = 200
    files['c05-parameters-beyond-the-file.c3d'] = bytes(bad)
    c = C3d(); c.extra_offsets = {'RATE': -10}  # points back into an earlier record
    files['c06-offset-backwards.c3d'] = c.bytes()
    c = C3d(); c.extra_offsets = {'USED': 0x7FFF}
    files['c07-offset-beyond-the-section.c3d'] = c.bytes()
    c = C3d(); c.early.append((1, 'HUGE', 4, [255] * 7, b''))
    files['c08-dimensions-255-to-the-7th.c3d'] = c.bytes()
    c = C3d(); c.standard['USED'] = (2, [], c.i16(65535)); c.header_points = 65535
    files['c09-points-65535.c3d'] = c.bytes()
    c = C3d(); c.standard['FRAMES'] = (2, [], c.i16(65535))
    files['c10-frames-65535-holds-4.c3d'] = c.bytes()
    c = C3d(); c.param(1, 'LONG_FRAMES', 4, [], c.f(4e9))
    files['c11-long-frames-4e9.c3d'] = c.bytes()
    for name, rate in (('c12-rate-0.c3d', 0.0), ('c13-rate-nan.c3d', float('nan')),
                       ('c14-rate-1e9.c3d', 1e9), ('c15-rate-negative.c3d', -100.0)):
        c = C3d(rate=rate); files[name] = c.bytes()
    c = C3d(); c.scale = float('nan'); files['c16-scale-nan.c3d'] = c.bytes()
    c = C3d(floats=False); c.scale = 0.0; files['c17-scale-0-int16.c3d'] = c.bytes()
    c = C3d(); c.data = c.f(float('nan')) + c.default_data()[4:]
    files['c18-coordinate-nan.c3d'] = c.bytes()
    c = C3d(); c.data = c.f(1e30) + c.default_data()[4:]
    files['c19-coordinate-1e30.c3d'] = c.bytes()
    c = C3d(); c.standard['DATA_START'] = (2, [], c.i16(1))
    files['c20-data-start-in-the-header.c3d'] = c.bytes()
    c = C3d(); c.standard['DATA_START'] = (2, [], c.i16(60000))
    files['c21-data-start-beyond-the-file.c3d'] = c.bytes()
    files['c22-cut-in-the-parameters.c3d'] = good[:512 + 40]
    files['c23-cut-in-the-data.c3d'] = good[:1024 + 20]
    rnd = random.Random(23)
    files['c24-random-bytes.c3d'] = bytes(rnd.randrange(256) for _ in range(4096))
    head = bytearray(rnd.randrange(256) for _ in range(4096)); head[1] = 0x50; head[0] = 2
    head[512 + 3] = 84
    files['c25-random-after-a-valid-key.c3d'] = bytes(head)
    c = C3d(points=0, frames=5); c.header_analog = 2
    g = 2; c.groups.append((g, 'ANALOG')); c.param(g, 'USED', 2, [], c.i16(2))
    c.data = b''.join(c.f(1.0) + c.f(2.0) for _ in range(5))
    files['c26-analog-only.c3d'] = c.bytes()
    c = C3d(); c.header_analog = 7
    c.groups.append((2, 'ANALOG')); c.param(2, 'USED', 2, [], c.i16(2))
    c.data = b''.join(c.default_data()[f * 48:(f + 1) * 48] + c.f(0.5) * 7 for f in range(4))
    files['c27-analog-does-not-split.c3d'] = c.bytes()
    # Odd but valid files: inspect reads them (EXPECT.tsv).
    c = C3d(); c.labels = ['caf\xe9', 'a\x01b', 'x' * 30]
    files['c28-latin1-and-control-labels.c3d'] = c.bytes()
    c = C3d(); c.groups.append((3, 'EVENT'))
    c.param(3, 'USED', 2, [], c.i16(1000))
    c.texts(3, 'LABELS', [b'Foot Strike', b'Foot Off'], 12)
    c.param(3, 'TIMES', 4, [2, 2], c.f(0.0) + c.f(0.01) + c.f(0.0) + c.f(float('inf')))
    files['c29-events-used-1000-time-inf.c3d'] = c.bytes()
    c = C3d(cpu=86, floats=False); c.extra_offsets = {}
    files['c30-sgi-int16.c3d'] = c.bytes()
    c = C3d(cpu=85); files['c31-dec-float.c3d'] = c.bytes()
    c = C3d(); c.groups.append((4, 'TRIAL'))
    c.param(4, 'ACTUAL_START_FIELD', 2, [2], c.i16(0xFFFF) + c.i16(0x7FFF))
    c.param(4, 'ACTUAL_END_FIELD', 2, [2], c.i16(0xFFFF) + c.i16(0x7FFF))
    files['c32-first-frame-2e9.c3d'] = c.bytes()
    c = C3d(); c.standard['USED'] = 'omit'; c.standard['LABELS'] = 'omit'; c.header_points = 3
    files['c33-no-point-used-no-labels.c3d'] = c.bytes()
    c = C3d(); c.early.append((0, 'ZERO_GROUP', 2, [], c.i16(1)))
    files['c34-group-id-0.c3d'] = c.bytes()
    # A header and parameters declaring 1.2 million frames of one int16 point, data to follow:
    # make-corpus.sh pads it to 9.6 MB (beyond the frames limit, within the file size limit).
    c = C3d(floats=False, points=1, frames=1)
    c.param(1, 'LONG_FRAMES', 4, [], c.f(1.2e6))
    files['c35-long-frames-1.2e6-header.c3d'] = c.bytes()
    for name, content in files.items():
        write(folder, name, content)
    print('make-c3d: %d files in %s' % (len(files), folder))


if __name__ == '__main__':
    main()
