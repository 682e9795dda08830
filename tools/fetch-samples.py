#!/usr/bin/env python3
"""Downloads the CMU sample takes into a cache folder and writes their MANIFEST.tsv.

    tools/fetch-samples.py DIR [--mirror URL] [--list TSV]      (or: ./dev fetch-samples DIR)

Each file of the list (resources/samples/cmu-asfamc.tsv: path, URL path, SHA-256, size, labels)
is fetched from URL + its URL path (default: the publisher, http://mocap.cs.cmu.edu/subjects/;
file:// mirrors work too) into DIR/<path>. Why so careful: these files feed measurements, and a
truncated or altered take analyses without complaint. So every download is checked against
its size and SHA-256 before it is renamed into place (a temporary file first: an interrupted
run never leaves a partial take), a file already in the cache is re-hashed rather than
trusted, and the manifest lists only verified files. One failed file never loses the others.

DIR/MANIFEST.tsv (written last, atomically) is what `stepgraph analyze DIR/MANIFEST.tsv` reads.
Exit codes: 0 every file verified, 1 some file missing or refused (each named on stderr, the
rest fetched and listed), 2 a usage error or an unreadable list.
"""

import argparse
import csv
import hashlib
import os
import sys
import tempfile
import urllib.error
import urllib.parse
import urllib.request

PUBLISHER = "http://mocap.cs.cmu.edu/subjects/"
HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_LIST = os.path.join(HERE, "..", "resources", "samples", "cmu-asfamc.tsv")
LIST_COLUMNS = ["file", "url_path", "sha256", "bytes", "subject", "actions", "frame_time_s",
                "frames", "description"]
MANIFEST_COLUMNS = ["file", "subject", "actions", "frame_time_s", "frames", "bytes", "license",
                    "description"]
LICENSE = "CMU Graphics Lab Motion Capture Database (NSF EIA-0196217); do not resell the data"
CHUNK = 1 << 16


class ListError(Exception):
    pass


def read_list(path):
    """The rows of the sample list; ListError names the file and line of a bad row."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            lines = [(n, line) for n, line in enumerate(f, 1) if not line.startswith("#")]
    except (OSError, UnicodeDecodeError) as e:
        raise ListError(f"{path}: cannot read the sample list: {e}")
    if not lines:
        raise ListError(f"{path}: no header line (expected the columns {', '.join(LIST_COLUMNS)})")
    reader = csv.reader((line for _, line in lines), delimiter="\t")
    header = next(reader)
    if header != LIST_COLUMNS:
        raise ListError(f"{path}:{lines[0][0]}: expected the columns {', '.join(LIST_COLUMNS)}, "
                        f"found {', '.join(header)}")
    rows = []
    for (number, _), cells in zip(lines[1:], reader):
        if len(cells) != len(LIST_COLUMNS):
            raise ListError(f"{path}:{number}: expected {len(LIST_COLUMNS)} tab-separated cells, "
                            f"found {len(cells)}")
        row = dict(zip(LIST_COLUMNS, cells))
        sha = row["sha256"].lower()
        if len(sha) != 64 or any(c not in "0123456789abcdef" for c in sha):
            raise ListError(f"{path}:{number}: sha256: expected 64 hexadecimal digits")
        if not row["bytes"].isdigit():
            raise ListError(f"{path}:{number}: bytes: expected a whole number of bytes")
        target = os.path.normpath(row["file"])
        if os.path.isabs(target) or target.startswith(".."):
            raise ListError(f"{path}:{number}: file: expected a path inside the cache folder, "
                            f"found {row['file']}")
        row["sha256"], row["line"] = sha, number
        rows.append(row)
    return rows


def hash_file(path):
    """(size, sha256) of a regular file, or None when there is none to read."""
    if not os.path.isfile(path):
        return None
    digest, size = hashlib.sha256(), 0
    with open(path, "rb") as f:
        while chunk := f.read(CHUNK):
            digest.update(chunk)
            size += len(chunk)
    return size, digest.hexdigest()


def verified(row, size, sha):
    if size != int(row["bytes"]):
        return f"{size} bytes where the list (line {row['line']}) says {row['bytes']}"
    if sha != row["sha256"]:
        return f"SHA-256 {sha} where the list (line {row['line']}) says {row['sha256']}"
    return None


def download(url, target, row):
    """Fetches url into target through a temporary file; returns an error text or None."""
    folder = os.path.dirname(target)
    os.makedirs(folder, exist_ok=True)
    limit = int(row["bytes"])
    fd, temporary = tempfile.mkstemp(prefix=".fetch-", dir=folder)
    try:
        digest, size = hashlib.sha256(), 0
        with os.fdopen(fd, "wb") as out, urllib.request.urlopen(url, timeout=60) as response:
            while chunk := response.read(CHUNK):
                size += len(chunk)
                if size > limit:  # a wrong file must not fill the disk before it is refused
                    return f"more than the {limit} bytes the list (line {row['line']}) says"
                digest.update(chunk)
                out.write(chunk)
            out.flush()
            os.fsync(out.fileno())
        problem = verified(row, size, digest.hexdigest())
        if problem:
            return problem
        os.replace(temporary, target)
        temporary = None
        return None
    except (urllib.error.URLError, OSError, ValueError) as e:
        return f"cannot download {url}: {getattr(e, 'reason', e)}"
    finally:
        if temporary and os.path.exists(temporary):
            os.unlink(temporary)


def write_manifest(folder, rows):
    fd, temporary = tempfile.mkstemp(prefix=".MANIFEST-", dir=folder)
    with os.fdopen(fd, "w", newline="", encoding="utf-8") as out:
        w = csv.writer(out, delimiter="\t", lineterminator="\n")
        w.writerow(MANIFEST_COLUMNS)
        for r in rows:
            w.writerow([r["file"], r["subject"], r["actions"], r["frame_time_s"], r["frames"],
                        r["bytes"], LICENSE, r["description"]])
        out.flush()
        os.fsync(out.fileno())
    os.chmod(temporary, 0o644)
    os.replace(temporary, os.path.join(folder, "MANIFEST.tsv"))


def main(argv):
    parser = argparse.ArgumentParser(
        prog="fetch-samples", description="Download the CMU sample takes into DIR, verified "
        "against the committed SHA-256 list, and write DIR/MANIFEST.tsv.")
    parser.add_argument("dir", help="cache folder (created; files already there are re-hashed)")
    parser.add_argument("--mirror", default=PUBLISHER,
                        help=f"base URL the list's url_path values are relative to "
                        f"(default {PUBLISHER}; file:///path/ for a local mirror)")
    parser.add_argument("--list", default=DEFAULT_LIST, help="sample list (TSV, see its header)")
    args = parser.parse_args(argv)
    try:
        rows = read_list(args.list)
    except ListError as e:
        print(f"fetch-samples: {e}", file=sys.stderr)
        return 2
    base = args.mirror if args.mirror.endswith("/") else args.mirror + "/"
    if "://" not in base:  # a plain folder is a local mirror
        base = urllib.parse.urljoin("file:", urllib.request.pathname2url(os.path.abspath(base)) + "/")
    os.makedirs(args.dir, exist_ok=True)
    good, failed, fetched = [], 0, 0
    for row in rows:
        target = os.path.join(args.dir, row["file"])
        cached = hash_file(target)
        if cached and not verified(row, *cached):
            good.append(row)
            continue
        problem = download(urllib.parse.urljoin(base, row["url_path"]), target, row)
        if problem:
            failed += 1
            print(f"fetch-samples: {target}: refused: {problem}" +
                  ("; the cached copy, which differs too, was left as it was" if cached else ""),
                  file=sys.stderr)
            continue
        fetched += 1
        good.append(row)
    write_manifest(args.dir, good)
    print(f"fetch-samples: {len(good)} of {len(rows)} files verified ({fetched} downloaded, "
          f"{len(good) - fetched} already cached), {failed} refused; wrote "
          f"{os.path.join(args.dir, 'MANIFEST.tsv')}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
