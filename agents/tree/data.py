"""Teaching data as CSV: one column per attribute, a class column, optional episode and step.

`read_csv` refuses bad files with the file and line named: an empty file, a missing target
column, ragged rows, duplicate column names.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

SEQUENCE_COLUMNS = ("episode", "step")


class DatasetError(ValueError):
    """A data file is malformed; the message names the file and, where it can, the line."""


@dataclass(frozen=True)
class Dataset:
    path: str
    header: list[str]
    rows: list[list[str]]  # every row has len(header) values

    def column(self, name: str) -> list[str]:
        if name not in self.header:
            raise DatasetError(
                f"{self.path}: no column {name!r} (columns: {', '.join(self.header)})"
            )
        k = self.header.index(name)
        return [r[k] for r in self.rows]

    def attributes(self, target: str, ignore: tuple[str, ...] = ()) -> list[str]:
        """Every column but the target, the ignored ones and the sequence columns."""
        self.column(target)
        for name in ignore:
            self.column(name)
        skip = {target, *ignore, *SEQUENCE_COLUMNS}
        return [h for h in self.header if h not in skip]

    def columns(self, names: list[str]) -> dict[str, list[str]]:
        return {n: self.column(n) for n in names}


def read_csv(path: str | Path) -> Dataset:
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise DatasetError(f"{path}: no such file") from None
    except UnicodeDecodeError as exc:
        raise DatasetError(f"{path}: not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    lines = list(csv.reader(text.splitlines()))
    numbered = [(k + 1, row) for k, row in enumerate(lines) if any(cell.strip() for cell in row)]
    if not numbered:
        raise DatasetError(f"{path}: empty file (expected a header line and data rows)")
    _, header = numbered[0]
    header = [h.strip() for h in header]
    if len(set(header)) != len(header) or any(not h for h in header):
        raise DatasetError(f"{path}:1: header has empty or repeated column names")
    rows = []
    for line, row in numbered[1:]:
        if len(row) != len(header):
            raise DatasetError(
                f"{path}:{line}: {len(row)} values, expected {len(header)} (one per column)"
            )
        rows.append([cell.strip() for cell in row])
    if not rows:
        raise DatasetError(f"{path}: a header but no data rows")
    return Dataset(str(path), header, rows)


def write_csv(path: str | Path, header: list[str], rows: list[list[str]]) -> None:
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(header)
        writer.writerows(rows)
