"""Compare a program's output with its answer file (tests/examples/answers/<name>.txt).

The answer file is the expected output, preceded by one line
    # tolerance rel=<r> abs=<a>
Both texts are split into words; a word that is a number must agree with the answer's within
|x - x_ref| <= max(a, r |x_ref|), every other word must be equal; an answer word '*' matches any word (a wall
time, a real-time factor). Lines that start with '#' are not compared.

Usage: compare_answer.py ANSWER_FILE OUTPUT_FILE   (exit status 0 when they agree)
"""
import re
import sys

NUM = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


def words(text):
    out = []
    for line in text.splitlines():
        if line.startswith("#"):
            continue
        out.extend(w.strip(",;:()") for w in line.split())
    return [w for w in out if w]


def main(answer_path, output_path):
    answer = open(answer_path).read()
    m = re.search(r"^# tolerance rel=(\S+) abs=(\S+)", answer, re.M)
    if not m:
        print("FAIL: %s has no '# tolerance rel=.. abs=..' line" % answer_path)
        return 1
    rel, ab = float(m.group(1)), float(m.group(2))
    ref, got = words(answer), words(open(output_path).read())
    if len(ref) != len(got):
        print("FAIL: %d words in the output, %d in the answer %s" % (len(got), len(ref), answer_path))
        return 1
    worst, bad = 0.0, []
    for r, g in zip(ref, got):
        if r == "*":
            continue
        if NUM.match(r) and NUM.match(g):
            x, x0 = float(g), float(r)
            d = abs(x - x0)
            tol = max(ab, rel * abs(x0))
            if x0 != 0:
                worst = max(worst, d / abs(x0))
            if d > tol:
                bad.append("%s (answer %s, tolerance %.3g)" % (g, r, tol))
        elif r != g:
            bad.append("'%s' (answer '%s')" % (g, r))
    if bad:
        print("FAIL: %s: %d words differ: %s" % (answer_path, len(bad), "; ".join(bad[:8])))
        return 1
    print("PASS: %s (%d words, worst relative difference %.3g, tolerance rel %g abs %g)" % (
        answer_path, len(ref), worst, rel, ab))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
