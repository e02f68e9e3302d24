"""The one REXS failure: a file that breaks a rule, naming the element and the rule."""


class RexsError(ValueError):
    """A REXS file (or a design to export) breaks a rule.

    ``element`` names where (``component 53 (cylindrical_gear) attribute normal_module``,
    ``XML line 4``, ``zip member model.rexs``); ``rule`` says what is wrong.
    """

    def __init__(self, element: str, rule: str) -> None:
        super().__init__(f"{element}: {rule}")
        self.element = element
        self.rule = rule
