"""Print the scenario keys as the Markdown table the README carries (tests check they agree).

python scripts/scenario_keys.py
"""

from __future__ import annotations

from twin.fields import describe
from twin.scenario import Scenario


def keys_table() -> str:
    """Every scenario key with its default, allowed values and meaning."""
    lines = ["| key | default | allowed | meaning |", "|---|---|---|---|"]
    for key, default, allowed, doc in describe(Scenario):
        if key.startswith("parcel.reference") or key.startswith("parcels[].reference."):
            continue  # [parcel] follows [reference]; [[parcels]] entries repeat the [reference] keys
        if key == "parcels[].reference":
            continue
        allowed_md, doc_md = allowed.replace("|", " \\| "), doc.replace("|", "\\|")
        lines.append(f"| `{key}` | `{default or '[]'}` | {allowed_md} | {doc_md} |")
        if key == "parcels[].mesh_scale":
            lines.append("| `parcels[].reference` | | table | this parcel's path: the keys of `[reference]` |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(keys_table())
