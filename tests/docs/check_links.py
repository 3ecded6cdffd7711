#!/usr/bin/env python3
"""Checks the documentation's relative links.

Reads README.md and every Markdown file under docs/ and data/ of the source tree given as the only
argument (default: the current directory), and fails when

  - a relative link or image, [text](path) or ![alt](path), names a file or folder that does not exist;
  - a link's #anchor, into the same file or another Markdown file, matches none of that file's
    headings (GitHub's heading ids: lower case, punctuation dropped, spaces turned into hyphens,
    -1, -2, ... after repeats) or explicit <a name="..."> / id="..." anchors;
  - README.md is longer than 350 lines (the landing page stays a landing page).

Links with a scheme (https:, http:, mailto:, ...) are not checked, nor is anything inside fenced code
blocks or inline code. Exit 0 when all is well, 1 with one "file:line: problem" line per finding.
Standard library only.
"""
import os
import re
import sys
import urllib.parse

README_MAX_LINES = 350
SCANNED_DIRS = ("docs", "data")

FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
HEADING = re.compile(r"^ {0,3}(#{1,6})[ \t]+(.*?)[ \t]*#*[ \t]*$")
SETEXT_UNDERLINE = re.compile(r"^ {0,3}(=+|-+)[ \t]*$")
EXPLICIT_ANCHOR = re.compile(r"""<a\s+[^>]*(?:name|id)\s*=\s*["']([^"']+)["']""", re.IGNORECASE)
INLINE_CODE = re.compile(r"(`+)(.+?)\1")
# The target after "](": <anything but >> or a run without spaces, with balanced parentheses one deep,
# then an optional title.
LINK_TARGET = re.compile(r"\]\(\s*(<[^>]*>|(?:[^()\s]|\([^()\s]*\))*)(?:\s+(?:\"[^\"]*\"|'[^']*'|\([^)]*\)))?\s*\)")
REFERENCE_DEFINITION = re.compile(r"^ {0,3}\[[^\]]+\]:\s*(<[^>]*>|\S+)")
SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")


def markdown_files(root):
    files = []
    readme = os.path.join(root, "README.md")
    if os.path.isfile(readme):
        files.append(readme)
    for folder in SCANNED_DIRS:
        for here, dirs, names in os.walk(os.path.join(root, folder)):
            dirs.sort()
            for name in sorted(names):
                if name.lower().endswith(".md"):
                    files.append(os.path.join(here, name))
    return files


def prose_lines(text):
    """(line number, line) for every line outside fenced code blocks."""
    fence = None
    for number, line in enumerate(text.split("\n"), 1):
        match = FENCE.match(line)
        if fence is None:
            if match:
                fence = match.group(1)
                continue
            yield number, line
        elif match and match.group(1)[0] == fence[0] and len(match.group(1)) >= len(fence) \
                and line.strip() == match.group(1):
            fence = None


def rendered_heading_text(text):
    """A heading's text as GitHub renders it, before the id is made from it."""
    text = re.sub(r"!\[([^\]]*)\]\([^)]*\)", r"\1", text)     # images: their alt text
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)      # links: their text
    text = re.sub(r"<[^>]+>", "", text)                        # inline HTML tags
    text = INLINE_CODE.sub(lambda m: m.group(2).strip(), text)  # code spans: their content
    text = re.sub(r"(\*{1,3}|_{1,3})(\S(?:.*?\S)?)\1", r"\2", text)  # emphasis
    text = re.sub(r"\\(.)", r"\1", text)                       # backslash escapes
    return text


def github_slug(text):
    kept = []
    for ch in rendered_heading_text(text).strip().lower():
        if ch.isalnum() or ch in "-_":
            kept.append(ch)
        elif ch == " ":
            kept.append("-")
    return "".join(kept)


def anchors_of(text):
    anchors = set()
    seen = {}
    previous = None
    for _, line in prose_lines(text):
        heading = None
        match = HEADING.match(line)
        if match:
            heading = match.group(2)
        elif previous is not None and previous.strip() and SETEXT_UNDERLINE.match(line) \
                and not HEADING.match(previous) and not previous.lstrip().startswith(("|", "-", "*", ">")):
            heading = previous.strip()
        if heading is not None:
            slug = github_slug(heading)
            count = seen.get(slug, 0)
            seen[slug] = count + 1
            anchors.add(slug if count == 0 else "%s-%d" % (slug, count))
        for explicit in EXPLICIT_ANCHOR.findall(line):
            anchors.add(explicit)
        previous = line
    return anchors


def link_targets(line):
    """Every link or image target on a line of prose, inline code left out."""
    without_code = INLINE_CODE.sub(lambda m: " " * len(m.group(0)), line)
    targets = [m.group(1) for m in LINK_TARGET.finditer(without_code)]
    definition = REFERENCE_DEFINITION.match(without_code)
    if definition:
        targets.append(definition.group(1))
    return [t[1:-1] if t.startswith("<") and t.endswith(">") else t for t in targets]


def check(root):
    problems = []
    root = os.path.abspath(root)
    anchor_cache = {}

    def anchors(path):
        if path not in anchor_cache:
            with open(path, encoding="utf-8") as f:
                anchor_cache[path] = anchors_of(f.read())
        return anchor_cache[path]

    files = markdown_files(root)
    if not files:
        problems.append("%s: no README.md and no Markdown under %s" % (root, ", ".join(SCANNED_DIRS)))
    for path in files:
        shown = os.path.relpath(path, root)
        with open(path, encoding="utf-8") as f:
            text = f.read()
        if shown == "README.md":
            lines = text.count("\n") + (0 if text.endswith("\n") or not text else 1)
            if lines > README_MAX_LINES:
                problems.append("README.md: %d lines, more than the %d a landing page may have "
                                "(move the detail into docs/guide/)" % (lines, README_MAX_LINES))
        for number, line in prose_lines(text):
            for target in link_targets(line):
                if not target or SCHEME.match(target) or target.startswith("//"):
                    continue
                where, _, anchor = target.partition("#")
                where = urllib.parse.unquote(where)
                anchor = urllib.parse.unquote(anchor)
                if where:
                    base = root if where.startswith("/") else os.path.dirname(path)
                    resolved = os.path.normpath(os.path.join(base, where.lstrip("/")))
                    if not os.path.exists(resolved):
                        problems.append("%s:%d: (%s): no such file or folder" % (shown, number, target))
                        continue
                else:
                    resolved = path
                if anchor and resolved.lower().endswith(".md") and os.path.isfile(resolved):
                    if anchor not in anchors(resolved):
                        problems.append("%s:%d: (%s): no heading in %s has the id '%s'"
                                        % (shown, number, target, os.path.relpath(resolved, root), anchor))
    return files, problems


def main(argv):
    if len(argv) > 2:
        sys.stderr.write("usage: check_links.py [SOURCE_DIR]\n")
        return 2
    files, problems = check(argv[1] if len(argv) == 2 else ".")
    for problem in problems:
        print(problem)
    if problems:
        print("%d problem(s) in the documentation's links" % len(problems))
        return 1
    print("%d Markdown files: every relative link and anchor resolves" % len(files))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
