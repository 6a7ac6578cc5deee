#!/usr/bin/env python3
"""Fills the .ts files after
  lupdate -no-obsolete -locations none -I . app/gui views -ts translations/leme_en.ts translations/leme_pt_BR.ts
(run from the repository root): English translates to itself; Portuguese comes from
translations/pt_BR.py (a dict source -> translation). Prints any string still missing."""
import pathlib
import runpy
import sys
import xml.etree.ElementTree as ET

here = pathlib.Path(__file__).resolve().parent
portuguese = runpy.run_path(str(here / "pt_BR.py"))["pt"]
missing = []
for language, table in (("en", None), ("pt_BR", portuguese)):
    path = here / f"leme_{language}.ts"
    tree = ET.parse(path)
    for message in tree.getroot().iter("message"):
        source = message.find("source").text
        translation = message.find("translation")
        text = source if table is None else table.get(source)
        if text is None:
            missing.append(f"{language}: {source!r}")
            continue
        translation.text = text
        translation.attrib.pop("type", None)
    tree.write(path, encoding="utf-8", xml_declaration=True)
    # lupdate writes the DOCTYPE line; keep the file as lupdate would.
    content = path.read_text(encoding="utf-8")
    content = content.replace("<?xml version='1.0' encoding='utf-8'?>\n",
                              '<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n', 1)
    path.write_text(content + ("" if content.endswith("\n") else "\n"), encoding="utf-8")
for line in missing:
    print("missing", line)
sys.exit(1 if missing else 0)
