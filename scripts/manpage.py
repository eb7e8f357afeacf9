#!/usr/bin/env python3
"""The sections of odesim's man page that the README writes (scripts/manpage includes them in help2man's
page): DESCRIPTION (the README's opening), EXAMPLES (the commands of its Recipes), FILES (its Scenario
files section and the tableau file format of Your own method) and OUTPUT (its Trajectory CSV, Summary
and Verdict sections), as help2man include sections in roff.

    python3 scripts/manpage.py README.md > sections.h2m

Standard library only.
"""
import re
import sys


SUPER, SUB = "⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺", "₀₁₂₃₄₅₆₇₈₉ₙᵢⱼₖ"
SUPER_ASCII = str.maketrans(SUPER, "0123456789-+")
SUB_ASCII = str.maketrans(SUB, "0123456789nijk")


def roff(text):
    """Markdown prose as roff text: code spans and emphasis dropped; backslashes, leading dots and brackets
    (help2man's section marks) escaped; every character beyond ASCII as groff's \\[uXXXX], which it renders
    in any locale."""
    text = re.sub(r"\[([^\]]+)\]\([^)]+\)", r"\1", text)  # links: their text
    text = text.replace("**", "").replace("`", "").replace("\\|", "|")
    text = text.replace("\\", "\\e")
    # superscripts and subscripts as ^ and _ runs (10⁻² as 10^-2, t₀ as t_0); then what ASCII lacks
    text = re.sub("[%s]+" % SUPER, lambda m: "^" + m.group(0).translate(SUPER_ASCII), text)
    text = re.sub("[%s]+" % SUB, lambda m: "_" + m.group(0).translate(SUB_ASCII), text)
    text = text.replace("…", "...")
    text = "".join(c if ord(c) < 128 else "\\[u%04X]" % ord(c) for c in text)
    return "\n".join(("\\&" + line) if line.startswith((".", "'", "[")) else line for line in text.split("\n"))


def section(lines, heading):
    """The lines under `heading` up to the next heading of the same or a higher level."""
    level = heading.split(" ")[0]
    start = lines.index(heading) + 1
    end = start
    while end < len(lines) and not (lines[end].startswith("#") and len(lines[end].split(" ")[0]) <= len(level)):
        end += 1
    return lines[start:end]


def paragraphs(lines):
    """Prose paragraphs and bullet items (code blocks and tables left out), each joined into one line."""
    out, current, in_code = [], [], False
    for line in lines:
        if line.startswith("```"):
            in_code = not in_code
            if current:
                out.append(" ".join(current))
                current = []
            continue
        if in_code or line.startswith("|") or line.startswith("!["):
            continue
        if not line.strip() or line.startswith("- "):
            if current:
                out.append(" ".join(current))
            current = [line[2:].strip()] if line.startswith("- ") else []
            continue
        current.append(line.strip())
    if current:
        out.append(" ".join(current))
    return [p for p in out if p]


def table_rows(lines):
    """(key, meaning) of each row of the first table in `lines`."""
    rows = []
    for line in lines:
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("|") and len(cells) >= 2 and not set(cells[0]) <= set("-") and cells[0] not in ("key", "flag", "file", "`warning`"):
            rows.append((cells[0], " | ".join(cells[1:])))
    return rows


def code_blocks(lines, kind):
    """The code blocks of `kind` (console, toml) in `lines`."""
    blocks, block = [], None
    for line in lines:
        if block is None and line.strip() == "```" + kind:
            block = []
        elif block is not None and line.strip() == "```":
            blocks.append(block)
            block = None
        elif block is not None:
            block.append(line)
    return blocks


def main(argv):
    lines = open(argv[1], encoding="utf-8").read().split("\n")
    out = []
    # DESCRIPTION: the opening, up to its first example
    opening = []
    for line in lines[1:]:
        if line.startswith("```") or line.startswith("## "):
            break
        opening.append(line)
    out.append("[=DESCRIPTION]")
    for p in paragraphs(opening):
        p = p.split(" Explicit Euler on the spring at dt")[0]  # what the README's first example shows
        out += [roff(p), ".PP"]
    # EXAMPLES: each recipe's lead-in and its commands
    out.append("[EXAMPLES]")
    recipes = section(lines, "## Recipes")
    lead = None
    for line in recipes:
        m = re.match(r"^\*\*(.+?)\*\*", line)
        if m:
            lead = m.group(1)
        if line.startswith("$ ") and lead:
            out += [".TP", roff(lead), ".nf", roff(line[2:]), ".fi"]
            lead = None
        elif line.startswith("$ "):
            out += [".nf", roff(line[2:]), ".fi"]
    # FILES: the scenario files, and the tableau file format
    out.append("[FILES]")
    for p in paragraphs(section(lines, "### Scenario files"))[:1]:
        out += [roff(p), ".PP"]
    own = section(lines, "## Your own method")
    out += [roff(paragraphs(own)[0]), ".PP", ".nf"]
    out += [roff(l) for l in code_blocks(own, "toml")[0]] + [".fi", ".PP"]
    # OUTPUT: the trajectory's columns, the summary's keys, the verdict's words
    out.append("[OUTPUT]")
    for p in paragraphs(section(lines, "### Trajectory CSV"))[:2]:
        out += [roff(p), ".PP"]
    out += ["The summary's keys:"]
    for key, meaning in table_rows(section(lines, "### Summary")):
        out += [".TP", ".B " + roff(key), roff(meaning)]
    out += [".PP"]
    for p in paragraphs(section(lines, "### Verdict"))[:1]:
        out += [roff(p), ".PP"]
    for key, meaning in table_rows(section(lines, "### Verdict")):
        out += [".TP", ".B " + roff(key), roff(meaning)]
    print("\n".join(out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
