"""The interface's language: English, or Simplified Chinese from a Qt translation.

Every string a user sees goes through Qt's translation system. The Chinese
translation is ``app/qt/i18n/freerot_zh_CN.ts`` in the repository, compiled
with ``pyside6-lrelease`` to the ``.qm`` beside it that ships with the package.
The language follows the system's locale until one is chosen in View > Language.

The freerot library speaks English. Its step names, explanations and errata
are translated here by their English text, with the numbers in them taken out
as ``%1``, ``%2`` … so that one translation serves every axis and angle.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path

from PySide6.QtCore import (
    QCoreApplication,
    QLibraryInfo,
    QLocale,
    QObject,
    QSettings,
    QTranslator,
)
from PySide6.QtGui import QAction, QActionGroup
from PySide6.QtWidgets import QMenu, QMessageBox, QWidget

#: The languages offered, by Qt locale name, with each one's own name for itself.
LANGUAGES = {"en": "English", "zh_CN": "简体中文"}
SETTING = "view/language"
FOLDER = Path(__file__).resolve().parent / "i18n"
#: The context of the library's strings in the translation.
LIBRARY = "freerot"

#: A number as the library writes it: not part of a name such as c2 or R3.
NUMBER = re.compile(r"(?<![A-Za-z0-9_.])[−-]?\d+(?:\.\d+)?")
#: A CJK font with Latin and Greek letters too, for the scene's text in Chinese.
CJK_FONTS = (
    "/usr/share/fonts/truetype/wqy/wqy-microhei.ttc",
    "/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc",
    "/System/Library/Fonts/PingFang.ttc",
    "C:/Windows/Fonts/msyh.ttc",
)


def system_language() -> str:
    """The offered language nearest to the system's locale."""
    return "zh_CN" if QLocale.system().name().startswith("zh") else "en"


def saved_language(settings: QSettings) -> str:
    """The language chosen in the settings, or the system's."""
    name = str(settings.value(SETTING, ""))
    return name if name in LANGUAGES else system_language()


class Translations(QObject):
    """The language a window chose, and the translators it gave the application.

    Qt keeps its translators on the QApplication, one per process: a language
    installed here translates every window's text. What belongs to the window
    is its choice, :attr:`language`, and its own translators, which it
    removes when it installs another language or is closed (:meth:`remove`);
    another window's stay.

    Attributes
    ----------
    language : str
        The language installed last through this object, ``"en"`` before any.
    """

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.language = "en"
        self._installed: list[QTranslator] = []

    def install(self, language: str) -> bool:
        """Load the translations of ``language`` into the application.

        Returns
        -------
        bool
            Whether freerot's own translation was found (English needs none).

        Raises
        ------
        ValueError
            When ``language`` is not one of :data:`LANGUAGES`.
        """
        if language not in LANGUAGES:
            raise ValueError(f"language: expected one of {', '.join(LANGUAGES)}, got {language!r}")
        application = QCoreApplication.instance()
        if application is None:
            return False
        self.remove()
        self.language = language
        if language == "en":
            return True
        found = False
        qt_folder = QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath)
        for name, folder in (
            (f"freerot_{language}", str(FOLDER)),
            (f"qtbase_{language}", qt_folder),
        ):
            translator = QTranslator(self)
            if translator.load(name, folder):
                application.installTranslator(translator)
                self._installed.append(translator)
                found = found or name.startswith("freerot")
        return found

    def remove(self) -> None:
        """Take this object's translators out of the application; the text is English again."""
        application = QCoreApplication.instance()
        for translator in self._installed:
            if application is not None:
                application.removeTranslator(translator)
            translator.deleteLater()
        self._installed.clear()
        self.language = "en"


def tr_args(text: str, *values: object) -> str:
    """``text`` with ``%1``, ``%2`` … replaced by ``values``, as Qt's ``arg`` does."""
    for index in range(len(values), 0, -1):
        text = text.replace(f"%{index}", str(values[index - 1]))
    return text


def template(text: str) -> tuple[str, list[str]]:
    """English library text with its numbers taken out as ``%1``, ``%2`` …, and the numbers."""
    numbers: list[str] = []

    def take(match: re.Match[str]) -> str:
        numbers.append(match.group(0))
        return f"%{len(numbers)}"

    return NUMBER.sub(take, text), numbers


#: A hyphen that stands for a minus sign: before a digit, and not inside a word or an
#: exponent (1e-06) or after a closing bracket.
ASCII_MINUS = re.compile(r"(?<![A-Za-z0-9_.)\]])-(?=\d)")


def library_text(text: str) -> str:
    """A string from the freerot library in the interface's language, with true minus signs.

    The library writes plain ASCII for terminals and code; the window writes −, as its
    panels and captions do, so that a step's text and its list agree.
    """
    if not text:
        return text
    # Translated by the application's translators, whichever window installed them: with
    # none, or none for this text, Qt hands the template back and the text stays English.
    shape, numbers = template(text)
    translated = QCoreApplication.translate(LIBRARY, shape)
    if translated != shape:
        text = tr_args(translated, *numbers)
    return ASCII_MINUS.sub("−", text)


def scene_font(default: str, language: str) -> str:
    """The scene's font file: ``default``, or a CJK font where ``language`` needs one."""
    if language.startswith("zh"):
        for path in CJK_FONTS:
            if Path(path).is_file():
                return path
    return default


class LanguageMenu(QMenu):
    """View > Language: English or 简体中文, remembered, in effect from the next start.

    Parameters
    ----------
    settings : QSettings
    translations : Translations
        The window's language, the one in use now.
    """

    def __init__(
        self, settings: QSettings, translations: Translations, parent: QWidget | None = None
    ) -> None:
        super().__init__(QCoreApplication.translate("LanguageMenu", "&Language"), parent)
        self.settings = settings
        self.translations = translations
        group = QActionGroup(self)
        self.language_actions: dict[str, QAction] = {}
        for name, title in LANGUAGES.items():
            action = QAction(title, self, checkable=True)
            action.setChecked(name == translations.language)
            action.triggered.connect(lambda _=False, n=name: self.choose(n))
            group.addAction(action)
            self.addAction(action)
            self.language_actions[name] = action

    def choose(self, name: str, ask: Callable[[str], None] | None = None) -> None:
        """Remember ``name`` for the next start, and say so."""
        self.settings.setValue(SETTING, name)
        self.language_actions[name].setChecked(True)
        if name == self.translations.language:
            return
        # Both languages at once, since the reader chose the one they read.
        message = (
            "The interface will be in English the next time freerot starts."
            if name == "en"
            else "下次启动 freerot 时界面将使用简体中文。"
        )
        if ask is not None:
            ask(message)
        else:
            QMessageBox.information(self.parentWidget(), "freerot", message)
