"""docs/validation.md's tables agree with the tests line by line.

Every row of an "Independent references" or "Consistency checks" table names, in its "test: check" column, the
checks it stands on as `FILE:LINE` (FILE a test source under tests/, by its name or its path from tests/),
usually followed by the check's message in quotes. For each reference this test verifies that FILE exists
(one file of that name), that LINE exists and holds a check (a CHECK... macro or vtg_test_report in C;
check, check_le, raises or assert in Python or shell), and that the quoted message, with its placeholders
(..., <name>, N, printf conversions) left out, appears in that check's statement (from LINE to its closing
parenthesis, with the lines before it that prepare its message) in the same order. A row without a check in the suite says so: its column starts with "none (" (a bench,
an example run, a code review). Usage: validation_refs.py [--fix] [REPO]; exit 1 when a row is stale.
--fix moves each stale reference whose quoted message is found at another check of the same file to that check
(the one nearest the old line) and rewrites docs/validation.md; what it cannot place is still reported.
"""
import os
import re
import sys

args = [a for a in sys.argv[1:] if a != "--fix"]
fix = "--fix" in sys.argv[1:]
repo = os.path.abspath(args[0] if args else os.path.join(os.path.dirname(__file__), "..", ".."))
doc_path = os.path.join(repo, "docs", "validation.md")
tests_dir = os.path.join(repo, "tests")

CHECK = re.compile(r"\b(CHECK\w*|vtg_test_report\w*|check\w*|raises|assert\w*)\s*\(")
REF = re.compile(r"`([\w./-]+\.(?:c|py|sh)):(\d+)`")
# placeholders in a quoted message: ellipses, <name>, a lone N, C.. (one of C11/C22/C23), printf conversions,
# the signs -+ / +- / ∓ and escaped table bars
PLACEHOLDER = re.compile(r"…|\.\.\.|<[^>]*>|%[-+#0-9.]*[a-zA-Z]|\\\||\bN\b|\bC\.\.|∓|-\+|\+-")

by_name = {}
for root, _dirs, files in os.walk(tests_dir):
    for f in files:
        if f.endswith((".c", ".py", ".sh")):
            by_name.setdefault(f, []).append(os.path.join(root, f))
_lines = {}


def source(name):
    """Absolute path of a test source named by its file name or its path from tests/; None if not unique."""
    if "/" in name:
        p = os.path.join(tests_dir, name)
        return p if os.path.isfile(p) else None
    hits = by_name.get(name, [])
    return hits[0] if len(hits) == 1 else None


def lines(path):
    if path not in _lines:
        with open(path, encoding="utf-8") as f:
            _lines[path] = f.read().split("\n")
    return _lines[path]


def pieces(message):
    return [p.strip() for p in PLACEHOLDER.split(message) if len(p.strip()) >= 3]


def check_ref(name, line, message):
    """None if the reference holds, else what is wrong."""
    path = source(name)
    if path is None:
        n = len(by_name.get(name, []))
        return "%s: %s" % (name, "no such test source" if n == 0 else "%d files of that name" % n)
    text = lines(path)
    if not 1 <= line <= len(text):
        return "%s:%d: the file has %d lines" % (name, line, len(text))
    if not CHECK.search(text[line - 1]):
        return "%s:%d: no check on that line: %s" % (name, line, text[line - 1].strip()[:80])
    if message is not None:
        stmt = statement(text, line)
        # the message of one case of a loop may start with the case's name ("zhai: ..." for "%s: ...")
        variants = [message, re.sub(r"^[\w.-]+: ", "", message, count=1)]
        missing = [m for m in (in_order(pieces(v), stmt) for v in variants) if m is not None]
        if len(missing) == len(variants):
            return "%s:%d: message %r not in the check (missing %r)" % (name, line, message, missing[0])
    return None


def statement(text, line):
    """The check's statement: from LINE to where its parentheses close (at most 8 lines), preceded by the lines
    after the previous check that prepare its message (a snprintf into a buffer; at most 4 lines)."""
    depth, end = 0, line - 1
    for end in range(line - 1, min(len(text), line + 7)):
        depth += text[end].count("(") - text[end].count(")")
        if depth <= 0:
            break
    start = line - 1
    while start > max(0, line - 5) and not CHECK.search(text[start - 1]):
        start -= 1
    # adjacent string literals are one message ("a " "b" in C and Python)
    joined = re.sub(r'"\s+"', "", " ".join(text[start:end + 1]))
    return joined.replace('\\"', '"').replace("%%", "%")


def in_order(parts, text):
    """None if the parts occur in text in this order, else the first one missing."""
    pos = 0
    for p in parts:
        k = text.find(p, pos)
        if k < 0:
            return p
        pos = k + len(p)
    return None


def relocate(name, line, message):
    """The line of the check of the same file whose statement holds the message, nearest to line; or None."""
    path = source(name)
    if path is None or message is None:
        return None
    text = lines(path)
    best = None
    for j in range(1, len(text) + 1):
        if CHECK.search(text[j - 1]) and check_ref(name, j, message) is None:
            if best is None or abs(j - line) < abs(best - line):
                best = j
    return best


def table_rows(doc):
    """(line number, section heading, test column) of each row of the two kinds of table."""
    section, header = None, False
    for n, row in enumerate(doc.split("\n"), 1):
        if row.startswith("#"):
            section = row if row.startswith("### ") and ("Independent" in row or "Consistency" in row) else None
            header = False
            continue
        if section is None or not row.startswith("|"):
            continue
        cells = [c.strip() for c in row.strip().strip("|").split(" | ")]
        if not header:  # the header row, then the |---| row
            header = cells[1].startswith("test") if len(cells) > 1 else False
            continue
        if set(row.replace("|", "").strip()) <= set("-: "):
            continue
        yield n, section, cells[1] if len(cells) > 1 else ""


def main():
    with open(doc_path, encoding="utf-8") as f:
        doc = f.read()
    problems, fixes, nrows, nrefs, nnone = [], [], 0, 0, 0
    for n, section, cell in table_rows(doc):
        nrows += 1
        refs = list(REF.finditer(cell))
        if not refs:
            if cell.startswith("none ("):
                nnone += 1
            else:
                problems.append("docs/validation.md:%d (%s): no `FILE:LINE` of a check and not 'none (...)': %s"
                                % (n, section[4:], cell[:100]))
            continue
        for q in re.finditer(r'"[^"]*"', cell):  # every quoted message names its check
            if not re.search(r"`[\w./-]+:\d+`\s*$", cell[:q.start()]):
                problems.append("docs/validation.md:%d: message %s without a `FILE:LINE` before it" % (n, q.group(0)))
        for i, m in enumerate(refs):
            end = refs[i + 1].start() if i + 1 < len(refs) else len(cell)
            quoted = re.match(r'\s*"([^"]*)"', cell[m.end():end])
            nrefs += 1
            err = check_ref(m.group(1), int(m.group(2)), quoted.group(1) if quoted else None)
            if err and fix:
                moved = relocate(m.group(1), int(m.group(2)), quoted.group(1) if quoted else None)
                if moved is not None:
                    fixes.append((n, m.group(0), "`%s:%d`" % (m.group(1), moved)))
                    continue
            if err:
                problems.append("docs/validation.md:%d: %s" % (n, err))
    if fixes:
        rows = doc.split("\n")
        for n, old, new in fixes:
            rows[n - 1] = rows[n - 1].replace(old, new, 1)
            print("fixed: docs/validation.md:%d: %s -> %s" % (n, old, new))
        with open(doc_path, "w", encoding="utf-8") as f:
            f.write("\n".join(rows))
    for p in problems:
        print("FAIL: " + p)
    ok = nrows > 100 and nrefs > nrows and not problems
    print("%s: %d table rows, %d references to checks, %d rows without a check in the suite ('none (...)'), "
          "%d stale" % ("PASS" if ok else "FAIL", nrows, nrefs, nnone, len(problems)))
    print("%d passed, %d failed" % ((1, 0) if ok else (0, 1)))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
