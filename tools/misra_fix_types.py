#!/usr/bin/env python3
"""Mechanical MISRA C:2012 rule 10.4 and 14.4 fixes (tools/misra_fix.sh, docs/misra.md): an integer
constant written beside an operand of another essential type category gets that category.

The pairs are those cppcheck's misra addon (the gate's checker, same version) reports: for each
10.4 finding its operand pair is recomputed from cppcheck's dump with the addon's own functions,
and only an unsuffixed decimal or hex integer literal, written in the src/ file itself (not a
macro expansion), is rewritten:
  unsigned operand vs signed literal:  N -> Nu     the other operand is unsigned int or wider
                                                   (the literal was converted to it already), or
                                                   any unsigned type in a comparison
  floating operand vs integer literal: N -> N.0 / N.0f  (exact: converted at compile time before);
                                       -N -> -N.0 beside a double
The literal must be an operand of the reported operator itself (not inside a sub-expression).
Rule 14.4 (edit_14_4): if (p) -> if (p != NULL), if (f & M) -> if ((f & M) != 0u).
Rule 15.7 (edits_15_7): an if ... else if chain without a final else gets an empty one with a
comment. clang-format (tools/misra_fix.sh) lays the edits out.
Nothing else is touched (signed/enum/bool mixes are fixed by hand or deviated). The generated
code is unchanged (tools/misra_objcmp.sh). Idempotent: a rewritten literal no longer mismatches.
usage: misra_fix_types.py [--build build] FILE.c ..."""
import argparse
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ADDONS = Path("/usr/lib/x86_64-linux-gnu/cppcheck/addons")
sys.path.insert(0, str(ADDONS))
import cppcheckdata  # noqa: E402
import misra  # noqa: E402

OPS = {'+', '-', '*', '/', '%', '&', '|', '^', '+=', '-=', ':'}
LIT = re.compile(r"^(0[xX][0-9a-fA-F]+|[1-9][0-9]*|0)$")


def pair(tok):
    """The operand pair the addon's misra_10_4 compares (misra.py, cppcheck 2.10)."""
    a, b = tok.astOperand1, tok.astOperand2
    aop = a.str in OPS or a.isComparisonOp
    bop = b.str in OPS or a.isComparisonOp  # sic: the addon tests astOperand1 here
    if aop and bop:
        return a.astOperand2, b.astOperand1
    if aop:
        return a.astOperand2, b
    if b.str in OPS or b.isComparisonOp:
        return a, b.astOperand1
    return a, b


def violations(cfg):
    for tok in cfg.tokenlist:
        if tok.str not in OPS and not tok.isComparisonOp:
            continue
        if not tok.astOperand1 or not tok.astOperand2:
            continue
        if not tok.astOperand1.valueType or not tok.astOperand2.valueType:
            continue
        o1, o2 = pair(tok)
        e1, e2 = misra.getEssentialCategorylist(o1, o2)
        if not (e1 and e2) or e1 == e2:
            continue
        if tok.str in ("+=", "+", "-=", "-") and "char" in (e1, e2):
            continue
        if "Anonymous" in e1 or "Anonymous" in e2:
            continue
        yield tok, o1, e1, o2, e2


WIDE = ("int", "long", "long long")


def edit_for(tok, lit, lit_cat, other_cat):
    """The literal's new spelling, only when the rewrite cannot change any value or type: the
    literal is an operand of the reported operator itself and the other operand (as written, the
    whole of it) is an unsigned int or wider (the usual arithmetic conversions made the literal
    unsigned already), or, for a comparison, any unsigned type (a promoted unsigned char/short is
    never negative), or a float/double (the integer converted exactly)."""
    up = lit.astParent if lit is not None else None
    if lit and lit.isNumber and up is not None and up.str == "-" and up.astOperand2 is None and up.astParent is tok:
        lit = up  # the addon pairs the N of -N (its pair() descends into the unary minus)
    if lit and lit.str == "-" and lit.astOperand2 is None and lit.astParent is tok and other_cat == "float":
        # -N beside a floating operand: the N under the unary minus becomes N.0 (same value)
        other = tok.astOperand2 if lit is tok.astOperand1 else tok.astOperand1
        num = lit.astOperand1
        if (num is None or not num.isNumber or not num.isInt or num.isExpandedMacro or
                not re.match(r"^[1-9][0-9]*$|^0$", num.str) or other.valueType is None):
            return None
        if other.valueType.type == "double" and not other.isExpandedMacro:
            return num, num.str + ".0"
        return None
    if not lit or not lit.isNumber or not lit.isInt or lit.isExpandedMacro:
        return None
    if (re.match(r"^-[1-9][0-9]*$", lit.str) and lit.astParent is tok and other_cat == "float"
            and len(lit.str) <= 15):  # cppcheck folds -N into one token
        other = tok.astOperand2 if lit is tok.astOperand1 else tok.astOperand1
        if other.valueType and other.valueType.type == "double" and not other.isExpandedMacro:
            return lit, lit.str + ".0"
        return None
    if not LIT.match(lit.str) or lit_cat != "signed" or lit.astParent is not tok:
        return None
    other = tok.astOperand2 if lit is tok.astOperand1 else tok.astOperand1
    vt = other.valueType
    if vt is None or vt.pointer or other.isExpandedMacro:  # a macro's type is its definition's
        return None
    if other.str == "(" and (other.astOperand1 is None or other.astOperand1.isExpandedMacro):
        return None
    if other_cat == "unsigned" and vt.sign == "unsigned" and (vt.type in WIDE or tok.isComparisonOp):
        if int(lit.str, 0) > 0xFFFFFFFF:
            return None
        return lit, lit.str + "u"
    if other_cat == "float" and not lit.str.lower().startswith("0x") and len(lit.str) <= 15:
        if vt.type == "float":
            return lit, lit.str + ".0f"
        if vt.type == "double":
            return lit, lit.str + ".0"
    return None


LOWER = {"&", "|", "^", "=", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "<<=", ">>=", "?", ","}


def edit_14_4(tok):
    """Rule 14.4: the controlling expression of an if/while that the addon finds not boolean
    (its misra_14_4: the '(' after if/while, isBoolExpression) compared explicitly: a pointer
    with NULL, an integer with 0u / 0 (unsigned / signed). Written on one line only. The
    comparison is what C does implicitly: same code."""
    if tok.str != "(" or not tok.astOperand1 or tok.astOperand1.str not in ("if", "while"):
        return None
    cond, close = tok.astOperand2, tok.link
    if cond is None or close is None or misra.isBoolExpression(cond) or tok.isExpandedMacro:
        return None
    if close.linenr != tok.linenr or close.file != tok.file or not tok.file.startswith("src/"):
        return None
    vt = cond.valueType
    if vt is None:
        return None
    if vt.pointer:
        zero = "NULL"
    elif vt.type in ("char", "short", "int", "long", "long long") and vt.sign in ("signed", "unsigned"):
        zero = "0u" if vt.sign == "unsigned" else "0"
    else:
        return None
    text = Path(tok.file).read_text().split("\n")[int(tok.linenr) - 1]
    a, b = int(tok.column), int(close.column) - 1  # between the parentheses (columns 1-based)
    old = text[a:b]
    if not old or "/*" in old or "//" in old:
        return None
    new = f"({old}) != {zero}" if cond.str in LOWER else f"{old} != {zero}"
    return tok.file, tok.linenr, a + 1, old, new


ELSE = "} else {\n/* no other case: nothing to do */\n}"


def edits_15_7(cfg):
    """Rule 15.7: an if ... else if chain ends with an else (the addon's misra_15_7: the '}' of
    the last else-if body not followed by else). The else added is empty, with the comment the
    rule asks for: same code."""
    for scope in cfg.scopes:
        if scope.type != "Else" or not misra.simpleMatch(scope.bodyStart, "{ if ("):
            continue
        if scope.bodyStart.column > 0:
            continue
        tok = scope.bodyStart.next.next.link
        if not misra.simpleMatch(tok, ") {"):
            continue
        tok = tok.next.link
        if misra.simpleMatch(tok, "} else") or tok.isExpandedMacro or not tok.file.startswith("src/"):
            continue
        yield tok.file, tok.linenr, tok.column, "}", ELSE


def edits_of(src, build):
    with tempfile.TemporaryDirectory() as d:
        subprocess.run(["cppcheck", "--quiet", "--dump", "--std=c11", "-Iinclude", "-I" + build + "/gen",
                        "--suppress=missingIncludeSystem", "--cppcheck-build-dir=" + d, src],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        dumps = list(Path(d).glob("*.dump")) or [Path(src + ".dump")]
        out = set()
        for dump in dumps:
            data = cppcheckdata.parsedump(str(dump))
            for cfg in data.iterconfigurations():
                out.update(edits_15_7(cfg))
                for tok in cfg.tokenlist:
                    e = edit_14_4(tok)
                    if e:
                        out.add(e)
                for tok, o1, e1, o2, e2 in violations(cfg):
                    for lit, lc, oc in ((o1, e1, e2), (o2, e2, e1)):
                        e = edit_for(tok, lit, lc, oc)
                        if e and e[0].file.startswith("src/"):
                            out.add((e[0].file, e[0].linenr, e[0].column, e[0].str, e[1]))
        for ext in (".dump", ".ctu-info"):  # --dump writes these beside the source
            Path(src + ext).unlink(missing_ok=True)
        return out


def apply(edits):
    by_file = {}
    for f, line, col, old, new in edits:
        by_file.setdefault(f, []).append((int(line), int(col), old, new))
    n = 0
    for f, es in by_file.items():
        lines = Path(f).read_text().split("\n")
        for line, col, old, new in sorted(es, reverse=True):
            t = lines[line - 1]
            i = col - 1
            if old.startswith("-") and t[i:i + len(old)] != old and t[i - 1:i - 1 + len(old)] == old:
                i -= 1  # a folded -N token is placed at its digits
            # the literal must stand there as a whole token (not part of a longer number/name)
            after = t[i + len(old):]
            if t[i:i + len(old)] != old or re.match(r"[\w.]", after) or (new == ELSE and after.strip()):
                print(f"misra_fix_types: {f}:{line}:{col}: '{old}' not found, skipped", file=sys.stderr)
                continue
            lines[line - 1] = t[:i] + new + t[i + len(old):]
            n += 1
        Path(f).write_text("\n".join(lines))
    return n


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("files", nargs="+")
    ap.add_argument("--build", default="build")
    a = ap.parse_args()
    total = 0
    for src in a.files:
        for _ in range(4):  # a rewritten literal can expose the next pair of a chain
            n = apply(edits_of(src, a.build))
            total += n
            if n == 0:
                break
    print(f"misra_fix_types: {total} edits (10.4 literal categories, 14.4 explicit comparisons, 15.7 final else)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
