#!/usr/bin/env python3
"""Crafts the clips.bin an attacker would: the first take's block rewritten to declare FRAMES
frames with every joint "constant" (stored once), so that a small block stands for a motion of
FRAMES x joints x 56 bytes, and every checksum recomputed (the checksums detect accidents, not
tampering). The table beside it names the crafted database (its size and digest). The format is
the one io/include/stepgraph/io/ClipDatabaseFile.h describes; the block ends after the stored
values (a decoder that allocates the motion first never reaches its contacts).

    craft-clipdb.py SOURCE_DIR DEST_DIR FRAMES     (SOURCE_DIR: an analyze output folder)
"""
import json
import os
import struct
import sys

FNV_OFFSET, FNV_PRIME, MASK = 0xCBF29CE484222325, 0x100000001B3, (1 << 64) - 1


def fnv1a64(data):
    """Format 2's checksum: FNV-1a byte by byte."""
    h = FNV_OFFSET
    for b in data:
        h = ((h ^ b) * FNV_PRIME) & MASK
    return h


def checksum64(data):
    """Format 3's (io::clipChecksum64): FNV-1a's step over little-endian 64-bit words, the last
    one zero-extended, then over the byte count."""
    h = FNV_OFFSET
    data = bytes(data)
    for at in range(0, len(data), 8):
        word = int.from_bytes(data[at:at + 8], "little")
        h = ((h ^ word) * FNV_PRIME) & MASK
    return ((h ^ len(data)) * FNV_PRIME) & MASK


class Reader:
    def __init__(self, data, pos=0):
        self.data, self.pos = data, pos

    def take(self, n):
        out = self.data[self.pos:self.pos + n]
        if len(out) != n:
            raise ValueError("short read")
        self.pos += n
        return out

    def u8(self):
        return self.take(1)[0]

    def u32(self):
        return struct.unpack("<I", self.take(4))[0]

    def u64(self):
        return struct.unpack("<Q", self.take(8))[0]

    def string(self):
        return self.take(self.u32())

    def strings(self):
        for _ in range(self.u32()):
            self.string()

    def align8(self, base):
        self.pos = base + (self.pos - base + 7) // 8 * 8


def main(source, dest, frames):
    data = open(os.path.join(source, "clips.bin"), "rb").read()
    checksum = checksum64 if struct.unpack_from("<I", data, 8)[0] >= 3 else fnv1a64
    index_offset, index_size = struct.unpack_from("<QQ", data, 40)
    index = Reader(data, index_offset)
    takes = index.u32()
    if takes < 1:
        raise ValueError("no take to craft")
    id_bytes = index.string()
    entry = index.pos  # block offset, size, checksum follow the id
    block_offset, block_size, _ = struct.unpack_from("<QQQ", data, entry)
    block = Reader(data, block_offset)
    block.string()             # take id
    block.take(8)              # frame time
    frames_at = block.pos
    old_frames = block.u32()
    joints = block.u32()
    block.u8()                 # up axis
    block.string(); block.string(); block.take(8); block.string()  # path, format, unit, guess
    block.take(8)              # file frame offset and count
    block.strings(); block.strings()
    for _ in range(block.u32()):  # anomalies
        block.u8(); block.take(4); block.string()
    flags_at = block.pos
    rotation_constant = block.take(joints)
    translation_constant = block.take(joints)
    block.align8(block_offset)
    values_at = block.pos
    # The first stored value of every joint (each joint's values are contiguous).
    rotations, translations = [], []
    pos = values_at
    for j in range(joints):
        rotations.append(data[pos:pos + 32])
        pos += 32 * (1 if rotation_constant[j] else old_frames)
    for j in range(joints):
        translations.append(data[pos:pos + 24])
        pos += 24 * (1 if translation_constant[j] else old_frames)
    crafted = bytearray(data[block_offset:flags_at])
    struct.pack_into("<I", crafted, frames_at - block_offset, frames)
    crafted += b"\x01" * joints * 2
    while len(crafted) % 8:
        crafted += b"\0"
    crafted += b"".join(rotations) + b"".join(translations)
    # The file: header, the crafted block, the other blocks unchanged, the index rewritten.
    out = bytearray(data[:block_offset]) + crafted
    while len(out) % 8:
        out += b"\0"
    shift = len(out) - (block_offset + block_size + (-block_size) % 8)
    rest = data[block_offset + block_size + (-block_size) % 8:index_offset]
    out += rest
    new_index = bytearray(data[index_offset:index_offset + index_size])
    struct.pack_into("<QQ", new_index, entry - index_offset + 8, len(crafted), checksum(crafted))
    # Later blocks moved by `shift`: their offsets in the index follow.
    reader = Reader(bytes(new_index), 4)
    for i in range(takes):
        reader.string()
        at = reader.pos
        offset = struct.unpack_from("<Q", new_index, at)[0]
        if i > 0:
            struct.pack_into("<Q", new_index, at, offset + shift)
        reader.take(24)
        for _ in range(reader.u32()):  # skeleton: name, parent, offset, end site, channels
            reader.string(); reader.take(4 + 24 + 1); reader.take(reader.u32())
    new_index_offset = len(out)
    out += new_index
    struct.pack_into("<Q", out, 16, len(out))
    struct.pack_into("<QQQ", out, 40, new_index_offset, len(new_index), checksum(new_index))
    digest = checksum(out[:64])
    struct.pack_into("<Q", out, 64, digest)
    os.makedirs(dest, exist_ok=True)
    open(os.path.join(dest, "clips.bin"), "wb").write(out)
    table = json.load(open(os.path.join(source, "lookup.json")))
    table["clip_database"]["bytes"] = len(out)
    table["clip_database"]["digest"] = "%016x" % digest
    json.dump(table, open(os.path.join(dest, "lookup.json"), "w"))
    print(f"crafted {id_bytes.decode()}: {frames} frames x {joints} joints "
          f"({frames * joints * 56 / 2**20:.0f} MiB of motion) in a {len(crafted)}-byte block")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]))
