"""vmsim's MAT logs and MCAP recordings as columns, for plot_log.py and the Python module (one
reader of each format for both): `read_mat(path)` and `read_mcap(path)` give
({name: [values]}, {name: unit}, [names]) with `t` first, names as the bus has them.

- MAT (log kind `mat`): the struct NAME's fields under the bus names of its table NAME_signals
  ({field, bus name, unit} per column); read with scipy (Debian: python3-scipy).
- MCAP (log kind `mcap`, `vmsim run --record`): the channel /vmsim/signals (vmsim/msg/Signals,
  CDR), whose metadata names the values and their units, log time = simulated time as `t`. Read
  front to back, a cut `.part` up to its last complete record; chunks compressed with zstd
  (python3-zstd) or lz4 (python3-lz4), or none. A small reader of its own: no MCAP library for
  Python is packaged for Debian.
"""

import os
import struct
import sys

MAGIC = b"\x89MCAP0\r\n"
SIGNALS = "/vmsim/signals"


class LogError(ValueError):
    """A file these readers cannot read: the message names it and why."""



def read_mat(path):
    """A MAT log as columns (see the module's doc)."""
    try:
        import scipy.io
    except ImportError as e:
        raise LogError(f"{path}: reading a MAT log needs scipy for {sys.executable} ({e}): on Debian "
                       f"`apt install python3-scipy`")
    if str(path).endswith(".part") and os.path.exists(path) and os.path.getsize(path) == 0:
        raise LogError(f"{path}: a MAT log is written when the run ends; read it then, or log CSV to read "
                       f"the rows while the run goes on")
    try:
        m = scipy.io.loadmat(path, squeeze_me=True, struct_as_record=False)
    except FileNotFoundError as e:
        raise LogError(f"cannot read {path}: {e.strerror}")
    except Exception as e:  # scipy's readers raise many kinds on a file that is no MAT file
        raise LogError(f"cannot read {path} as a MAT file: {e or type(e).__name__}")
    tables = [k for k in m if k.endswith("_signals") and k[:-len("_signals")] in m]
    if len(tables) != 1:
        raise LogError(f"{path}: not a vmsim MAT log (no struct NAME with its table NAME_signals)")
    data, table = m[tables[0][:-len("_signals")]], m[tables[0]]

    def text(x):
        return x if isinstance(x, str) else "".join(str(c) for c in getattr(x, "ravel", lambda: [x])())

    rows = table.reshape(-1, 3) if hasattr(table, "reshape") else table
    names, units, cols = [], {}, {}
    for field, name, unit in rows:
        field, name = text(field), text(name)
        names.append(name)
        units[name] = text(unit)
        values = getattr(data, field, None)
        if values is None:
            raise LogError(f"{path}: the table names a field '{field}' the struct does not have")
        cols[name] = [float(v) for v in (values.ravel() if hasattr(values, "ravel") else [values])]
    return cols, units, names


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
            raise LogError(f"{path}: zstd chunks need the Python module zstd (Debian: python3-zstd)")
        return zstd.decompress(data)
    if kind == "lz4":
        try:
            import lz4.frame
        except ImportError:
            raise LogError(f"{path}: lz4 chunks need the Python module lz4 (Debian: python3-lz4)")
        return lz4.frame.decompress(data)
    raise LogError(f"{path}: chunks compressed with '{kind}' (this reader knows zstd and lz4)")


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


def read_mcap(path, topic=SIGNALS):
    """An MCAP recording's signals channel as columns (see the module's doc)."""
    try:
        data = open(path, "rb").read()
    except OSError as e:
        raise LogError(f"cannot read {path}: {e.strerror}")
    if not data.startswith(MAGIC):
        raise LogError(f"{path}: not an MCAP file (no MCAP magic)")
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
        raise LogError(f"{path}: no channel {topic} (record signals with `signals:` or `vmsim run --record`)")
    names = channel["names"]
    if rows and len(rows[0]) != len(names):
        raise LogError(f"{path}: {topic} carries {len(rows[0])} values, its metadata names {len(names)}")
    cols = {"t": t}
    for i, n in enumerate(names):
        cols[n] = [r[i] for r in rows]
    units = {"t": "s", **dict(zip(names, channel["units"]))}
    return cols, units, ["t"] + names
