"""Reads the flat `key: value` / `key: [a, b, c]` lines of an lsm safety_map.yaml (no PyYAML needed)."""

def load(path):
    out = {}
    for line in open(path):
        line = line.split("#", 1)[0].rstrip()
        if not line or line.startswith(" ") or ":" not in line:
            continue
        k, v = line.split(":", 1)
        v = v.strip()
        if v.startswith("["):
            out[k] = [float(x) for x in v.strip("[]").split(",")]
        else:
            try:
                out[k] = float(v)
            except ValueError:
                out[k] = v
    return out
