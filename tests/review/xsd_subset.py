"""Validation against the XSD subset that tests/review/junit.xsd uses (lxml and xmlschema are not
installed): global and local elements, named and inline complex and simple types, sequence and
choice with occurrence bounds, attributes with ``use``, simple content extensions, restrictions by
pattern of the built-in string, token, int, decimal and dateTime types."""

import re
from pathlib import Path
from xml.etree import ElementTree as ET

XS = "{http://www.w3.org/2001/XMLSchema}"
BUILTIN = {
    "xs:string": re.compile(r"(?s).*"),
    "xs:token": re.compile(r"(?:[^\s]+(?: [^\s]+)*)?"),
    "xs:int": re.compile(r"[+-]?\d{1,10}"),
    "xs:decimal": re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)"),
    "xs:dateTime": re.compile(
        r"-?\d{4,}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}(\.\d+)?(Z|[+-]\d{2}:\d{2})?"
    ),
}


class SchemaSubset:
    """An XSD read into its global elements and named
    types; ``errors(document)`` lists violations."""

    def __init__(self, path: Path) -> None:
        root = ET.parse(path).getroot()
        self.elements = {e.get("name"): e for e in root.findall(f"{XS}element")}
        self.types = {
            t.get("name"): t
            for t in [*root.findall(f"{XS}complexType"), *root.findall(f"{XS}simpleType")]
        }

    def errors(self, document: ET.Element) -> list[str]:
        found: list[str] = []
        declaration = self.elements.get(document.tag)
        if declaration is None:
            return [f"{document.tag}: not a global element of the schema"]
        self._element(declaration, document, document.tag, found)
        return found

    def _type(self, declaration: ET.Element) -> ET.Element | str:
        inline = declaration.find(f"{XS}complexType")
        if inline is None:
            inline = declaration.find(f"{XS}simpleType")
        if inline is not None:
            return inline
        name = declaration.get("type", "xs:string")
        return self.types.get(name, name)

    def _simple(self, kind: ET.Element | str, text: str, where: str, found: list[str]) -> None:
        if isinstance(kind, str):
            if kind not in BUILTIN:
                found.append(f"{where}: unsupported type {kind}")
            elif not BUILTIN[kind].fullmatch(text):
                found.append(f"{where}: {text!r} is not a valid {kind}")
            return
        restriction = kind.find(f"{XS}restriction")
        assert restriction is not None, f"{where}: only restrictions are supported"
        self._simple(
            self.types.get(restriction.get("base", ""), restriction.get("base", "")),
            text,
            where,
            found,
        )
        for pattern in restriction.findall(f"{XS}pattern"):
            if not re.fullmatch(pattern.get("value", ""), text):
                found.append(f"{where}: {text!r} does not match {pattern.get('value')}")

    def _element(
        self, declaration: ET.Element, node: ET.Element, where: str, found: list[str]
    ) -> None:
        kind = self._type(declaration)
        if isinstance(kind, str) or kind.tag == f"{XS}simpleType":
            if len(node) or node.attrib:
                found.append(f"{where}: a simple-typed element has no children or attributes")
            self._simple(kind, node.text or "", where, found)
            return
        content = kind.find(f"{XS}simpleContent/{XS}extension")
        holder = content if content is not None else kind
        declared = {a.get("name", ""): a for a in holder.findall(f"{XS}attribute")}
        for extra in set(node.attrib) - set(declared):
            found.append(f"{where}: attribute {extra} is not allowed")
        for name, attribute in declared.items():
            if name not in node.attrib:
                if attribute.get("use") == "required":
                    found.append(f"{where}: attribute {name} is required")
                continue
            self._simple(
                self.types.get(attribute.get("type", ""), attribute.get("type", "xs:string")),
                node.attrib[name],
                f"{where}@{name}",
                found,
            )
        if content is not None:
            if len(node):
                found.append(f"{where}: simple content has no child elements")
            self._simple(
                self.types.get(content.get("base", ""), content.get("base", "")),
                node.text or "",
                where,
                found,
            )
            return
        particle = next((p for p in kind if p.tag in (f"{XS}sequence", f"{XS}choice")), None)
        children = list(node)
        used = 0 if particle is None else self._particle(particle, children, 0, where, found)
        if used < len(children):
            found.append(f"{where}: unexpected element {children[used].tag} at position {used + 1}")

    def _particle(
        self,
        particle: ET.Element,
        children: list[ET.Element],
        start: int,
        where: str,
        found: list[str],
    ) -> int:
        low = int(particle.get("minOccurs", "1"))
        high = (
            float("inf")
            if particle.get("maxOccurs") == "unbounded"
            else int(particle.get("maxOccurs", "1"))
        )
        count, index = 0, start
        while count < high:
            after = self._once(particle, children, index, where, found)
            if after is None or (after == index and count >= low):
                break
            count, index = count + 1, after
        if count < low:
            tag = particle.get("name") or particle.tag.replace(XS, "xs:")
            found.append(f"{where}: expected {tag} at position {index + 1} (at least {low})")
        return index

    def _once(
        self,
        particle: ET.Element,
        children: list[ET.Element],
        index: int,
        where: str,
        found: list[str],
    ) -> int | None:
        if particle.tag == f"{XS}element":
            if index < len(children) and children[index].tag == particle.get("name"):
                self._element(
                    particle, children[index], f"{where}/{children[index].tag}[{index + 1}]", found
                )
                return index + 1
            return None
        if particle.tag == f"{XS}choice":
            for option in particle:
                if index < len(children) and children[index].tag == option.get("name"):
                    return self._particle(option, children, index, where, found)
            return None
        for item in particle:
            missing = len(found)
            index = self._particle(item, children, index, where, found)
            if len(found) > missing:
                return None
        return index
