"""The bus signals of a vmsim MCAP recording (log kind `mcap`, `vmsim run --record`) as columns, for
plot_log.py and the Python module: the channel /vmsim/signals (vmsim/msg/Signals, CDR), whose
metadata names the values and their units, with log time = simulated time as `t [s]`.

Reads the file front to back (a cut `.part` up to its last complete record): chunks compressed with
zstd (Debian: python3-zstd) or lz4 (python3-lz4), or uncompressed. A small reader of its own: no
MCAP library for Python is packaged for Debian.
"""

import struct

MAGIC = b"\x89MCAP0\r\n"
SIGNALS = "/vmsim/signals"


class McapError(Exception):
    """A file this reader cannot read: the message names it and why."""


def _string(b, at):
    n = struct.unpack_from("<I", b, at)[0]
    return b[at + 4:at + 4 + n].decode(), at + 4 + n


def _decompress(path, kind, data, size):
    if kind == "":
        return data
    if kind == "zstd":
        try:
            import zstd
        except ImportError:
            raise McapError(f"{path}: zstd chunks need the Python module zstd (Debian: python3-zstd)")
        return zstd.decompress(data)
    if kind == "lz4":
        try:
            import lz4.frame
        except ImportError:
            raise McapError(f"{path}: lz4 chunks need the Python module lz4 (Debian: python3-lz4)")
        return lz4.frame.decompress(data)
    raise McapError(f"{path}: chunks compressed with '{kind}' (this reader knows zstd and lz4)")


def _records(path, b, on_record):
    at = 0
    while at + 9 <= len(b):
        op, n = b[at], struct.unpack_from("<Q", b, at + 1)[0]
        if at + 9 + n > len(b):
            return  # a cut record: the rest of a crashed run's file
        body = b[at + 9:at + 9 + n]
        if op == 0x06:  # chunk
            size = struct.unpack_from("<Q", body, 16)[0]
            kind, k = _string(body, 28)
            length = struct.unpack_from("<Q", body, k)[0]
            _records(path, _decompress(path, kind, body[k + 8:k + 8 + length], size), on_record)
        else:
            on_record(op, body)
        if op == 0x02:  # footer
            return
        at += 9 + n


def read_signals(path, topic=SIGNALS):
    """({name: [values]}, {name: unit}, [names]) of the recording's signals channel, `t` first."""
    try:
        data = open(path, "rb").read()
    except OSError as e:
        raise McapError(f"cannot read {path}: {e.strerror}")
    if not data.startswith(MAGIC):
        raise McapError(f"{path}: not an MCAP file (no MCAP magic)")
    channel = {}  # the signals channel: id, names, units
    t, rows = [], []

    def on_record(op, body):
        if op == 0x04:  # channel: id, schema id, topic, encoding, metadata
            cid = struct.unpack_from("<H", body, 0)[0]
            name, at = _string(body, 4)
            if name != topic:
                return
            _, at = _string(body, at)
            end = at + 4 + struct.unpack_from("<I", body, at)[0]
            at += 4
            meta = {}
            while at < end:
                k, at = _string(body, at)
                meta[k], at = _string(body, at)
            channel.update(id=cid, names=meta.get("signal_names", "").split(","),
                           units=meta.get("signal_units", "").split(","))
        elif op == 0x05 and channel and struct.unpack_from("<H", body, 0)[0] == channel["id"]:
            log_time = struct.unpack_from("<Q", body, 6)[0]
            cdr = body[22:]
            # CDR (little endian, after a 4-byte header): stamp, frame_id, layout_id, values
            at = 8
            n = struct.unpack_from("<I", cdr, 4 + at)[0]
            at += 4 + n
            at += (-at) % 4 + 4  # layout_id
            at += (-at) % 4
            count = struct.unpack_from("<I", cdr, 4 + at)[0]
            at += 4
            at += (-at) % 8
            t.append(log_time * 1e-9)
            rows.append(struct.unpack_from(f"<{count}d", cdr, 4 + at))

    _records(path, data[8:], on_record)
    if not channel:
        raise McapError(f"{path}: no channel {topic} (record signals with `signals:` or `vmsim run --record`)")
    names = channel["names"]
    if rows and len(rows[0]) != len(names):
        raise McapError(f"{path}: {topic} carries {len(rows[0])} values, its metadata names {len(names)}")
    cols = {"t": t}
    for i, n in enumerate(names):
        cols[n] = [r[i] for r in rows]
    units = {"t": "s", **dict(zip(names, channel["units"]))}
    return cols, units, ["t"] + names
