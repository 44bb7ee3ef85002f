"""The dashboard's words in each language, with no Panel import.

Identifiers (modes, inputs, CSV columns, link keys) stay the same in every language; only what a
person reads is translated.  ``word(key, language)`` is a text of ``WORDS``; the inputs' labels sit in
``inputs.INPUTS`` and the lessons' in their files.
"""

import re

LANGUAGES = ("en", "fr")
MANUAL = "manual"


def same(label):
    """A label that reads the same in every language."""
    return {language: label for language in LANGUAGES}


MODE_LABELS = {
    "mode1": same("Mode 1"),
    "mode2": same("Mode 2"),
    "mode3": same("Mode 3"),
    "mode4": same("Mode 4"),
    "braking": {"en": "Braking", "fr": "Freinage"},
    "runup": {"en": "Run-up", "fr": "Montée en vitesse"},
    "locked_start": {"en": "Locked start", "fr": "Démarrage bloqué"},
    MANUAL: {"en": "Manual bench", "fr": "Banc manuel"},
}

WORDS = {
    "lesson_begin": {"en": "Begin", "fr": "Commencer"},
    "lesson_continue": {"en": "Continue", "fr": "Continuer"},
    "lesson_close": {"en": "Close the lesson", "fr": "Fermer la leçon"},
    "lesson_step": {"en": "Step {step} of {steps}", "fr": "Étape {step} sur {steps}"},
    "lesson_playing": {"en": "The bench runs to the next stop …", "fr": "Le banc tourne jusqu'au prochain arrêt …"},
    "lesson_predict": {
        "en": "Predict, then press Continue to watch the bench.",
        "fr": "Prédisez, puis appuyez sur Continuer pour observer le banc.",
    },
    "lesson_your_choice": {"en": "Your prediction: {choice}", "fr": "Votre prédiction : {choice}"},
    "lesson_right": {"en": "Right: {answer}", "fr": "Juste : {answer}"},
    "lesson_wrong": {
        "en": "Not this time. The bench shows: {answer}",
        "fr": "Pas cette fois. Le banc montre : {answer}",
    },
    "lesson_phase": {"en": "Phase: {phase}", "fr": "Phase : {phase}"},
    "lesson_done": {
        "en": "Lesson finished: {right} of {steps} predictions right.",
        "fr": "Leçon terminée : {right} prédictions justes sur {steps}.",
    },
    "title": {"en": "Fluid-coupling test bench", "fr": "Banc d'essai du coupleur hydraulique"},
    "inputs": {"en": "☰ Inputs", "fr": "☰ Réglages"},
    "units_and_view": {"en": "Units, view and language", "fr": "Unités, affichage et langue"},
    "download_run": {"en": "Download run (CSV)", "fr": "Télécharger l'essai (CSV)"},
    "open_measured": {
        "en": "Measured data: upload, compare, fit",
        "fr": "Données mesurées : importer, comparer, ajuster",
    },
    "open_families": {"en": "Families of runs: pin, sweep", "fr": "Familles d'essais : épingler, balayer"},
    "bench_full": {
        "en": "## The bench is full\n\nIts {sessions} sessions are all in use. Please try again in a minute.",
        "fr": "## Le banc est complet\n\nSes {sessions} sessions sont toutes occupées. Réessayez dans une minute.",
    },
    "measured_title": {"en": "Measured data", "fr": "Données mesurées"},
    "measured_recording": {"en": "Measured recording", "fr": "Enregistrement mesuré"},
    "measured_none": {
        "en": "No recording yet (CSV up to {megabytes} MiB; nothing is stored on the server).",
        "fr": "Pas encore d'enregistrement (CSV jusqu'à {megabytes} Mio ; rien n'est stocké sur le serveur).",
    },
    "measured_reading": {"en": "Reading {name} ...", "fr": "Lecture de {name} ..."},
    "measured_mapping": {
        "en": "Column mapping, one SOURCE_COLUMN=channel per line",
        "fr": "Correspondance des colonnes, une ligne COLONNE_SOURCE=canal chacune",
    },
    "measured_apply_mapping": {"en": "Apply mapping", "fr": "Appliquer la correspondance"},
    "measured_offset": {"en": "Time offset [s]", "fr": "Décalage temporel [s]"},
    "measured_align": {"en": "Align automatically", "fr": "Aligner automatiquement"},
    "measured_fit_names": {"en": "Parameters to fit", "fr": "Paramètres à ajuster"},
    "measured_fit": {"en": "Fit", "fr": "Ajuster"},
    "measured_cancel": {"en": "Cancel fit", "fr": "Annuler l'ajustement"},
    "measured_apply": {"en": "Apply fitted values", "fr": "Appliquer les valeurs ajustées"},
    "measured_fitting": {"en": "fitting: {count} simulations", "fr": "ajustement : {count} simulations"},
    "measured_was": {"en": "was", "fr": "avant"},
    "measured_rmse": {"en": "RMSE before -> after:", "fr": "RMSE avant -> après :"},
}
"""The dashboard's own words, by key and language; ``{name}`` fields are filled by ``word``."""


def word(key, language="en", **values):
    """The text ``key`` of ``WORDS`` in ``language``, its fields filled from ``values``."""
    return WORDS[key][language].format(**values)


BROWSER_WORDS = {
    "fr": {
        # the bench bar, the clock and the status lines (app/bench/bench_view.js)
        "Play": "Lecture",
        "Pause": "Pause",
        "Reset": "Remise à zéro",
        "Energy plot": "Bilan d'énergie",
        "Motor on": "Moteur marche",
        "Motor off": "Moteur arrêt",
        "Clutch engage": "Embrayer",
        "Clutch release": "Débrayer",
        "Brake lock": "Bloquer le frein",
        "Brake release": "Desserrer le frein",
        "Bench": "Banc",
        "Ready": "Prêt",
        "Playing": "En cours",
        "Paused": "En pause",
        "Finished": "Terminé",
        "of": "sur",
        "on": "marche",
        "off": "arrêt",
        "tripped": "déclenché",
        "off, relay tripped": "arrêt, relais déclenché",
        "locked": "bloqué",
        "clutch engaged": "embrayage fermé",
        "clutch released": "embrayage ouvert",
        "brake locked": "frein bloqué",
        "brake released": "frein desserré",
        "melted, oil drained": "fondu, huile vidangée",
        "intact": "intact",
        "Motor {motor} · {clutch} · {brake} · plug {plug} · fill {fill} %": "Moteur {motor} · {clutch} · {brake} · bouchon {plug} · remplissage {fill} %",
        "Power now: motor {motor} → clutch loss {clutch} → pump to oil {pump} → hydraulic loss {loss} → turbine {turbine} "
        "→ brake {brake}, flywheel {flywheel} · coupling efficiency {efficiency}": "Puissance : moteur {motor} → perte d'embrayage {clutch} → pompe vers l'huile {pump} → perte hydraulique "
        "{loss} → turbine {turbine} → frein {brake}, volant {flywheel} · rendement du coupleur {efficiency}",
        "Steady characteristic at {speed} rpm pump speed": "Caractéristique stationnaire à {speed} tr/min de pompe",
        ": {chosen} (dashed: {compared})": " : {chosen} (tirets : {compared})",
        "rpm": "tr/min",
        "speed": "vitesse",
        "torque": "couple",
        # the figures (app/bench/plots.py)
        "Speeds": "Vitesses",
        "Fluid velocity c2 and coupling slip": "Vitesse du fluide c2 et glissement du coupleur",
        "Torques": "Couples",
        "Oil temperature": "Température de l'huile",
        "Where the energy goes": "Où va l'énergie",
        "Steady characteristic": "Caractéristique stationnaire",
        "time [s]": "temps [s]",
        "slip [-]": "glissement [-]",
        "temperature [°C]": "température [°C]",
        "energy [J]": "énergie [J]",
        "torque [N·m]": "couple [N·m]",
        "motor": "moteur",
        "pump": "pompe",
        "turbine": "turbine",
        "c2 (left axis)": "c2 (axe de gauche)",
        "slip (right axis)": "glissement (axe de droite)",
        "M_P (meter 4)": "M_P (couplemètre 4)",
        "M_T (meter 7)": "M_T (couplemètre 7)",
        "brake": "frein",
        "oil": "huile",
        "measured": "mesuré",
        "fusible plug": "bouchon fusible",
        "brake work": "travail du frein",
        "hydraulic loss": "perte hydraulique",
        "clutch loss": "perte d'embrayage",
        "kinetic energy": "énergie cinétique",
        "motor work + kinetic energy at the start": "travail du moteur + énergie cinétique au départ",
        "steady torque": "couple stationnaire",
        "the other characteristic": "l'autre caractéristique",
        "operating point now": "point de fonctionnement actuel",
        # the schematic (assets/bench.svg)
        "Motor": "Moteur",
        "Clutch": "Embrayage",
        "Coupling": "Coupleur",
        "Flywheel": "Volant",
        "Brake": "Frein",
        # the run's events (model.simulator), marked on the plots
        "motor on": "moteur marche",
        "motor off": "moteur arrêt",
        "clutch engage": "embrayage",
        "clutch release": "débrayage",
        "brake lock": "blocage du frein",
        "brake release": "desserrage du frein",
        "clutch locked": "embrayage collé",
        "clutch slipping": "embrayage glisse",
        "turbine held": "turbine arrêtée",
        "turbine turning": "turbine tourne",
        "fusible plug melted": "bouchon fusible fondu",
        "coupling drained": "coupleur vidé",
        "relay tripped": "relais déclenché",
        "motor on refused: relay tripped": "démarrage refusé : relais déclenché",
        "set": "réglage",
        # the scenarios' titles (model/scenarios)
        "Braking: the turbine blocked from normal operation": "Freinage : la turbine bloquée en marche normale",
        "Locked start: the motor started against a blocked turbine": "Démarrage bloqué : le moteur démarré contre une turbine bloquée",
        "Mode 1: clutch start against a blocked turbine": "Mode 1 : démarrage par l'embrayage, turbine bloquée",
        "Mode 2: clutch start with a free turbine": "Mode 2 : démarrage par l'embrayage, turbine libre",
        "Mode 3: motor start against a blocked turbine": "Mode 3 : démarrage du moteur, turbine bloquée",
        "Mode 4: motor stop and restart with a free turbine": "Mode 4 : arrêt et redémarrage du moteur, turbine libre",
        "Run-up: direct-on-line start through the coupling": "Montée en vitesse : démarrage direct à travers le coupleur",
        "Manual bench": "Banc manuel",
    }
}
"""What the page's own script, figures and schematic say, by language, keyed by their English text; English
needs no table."""


MESSAGES = {
    "fr": (
        (
            r"(?P<label>[^;=]+?) = (?P<value>[^;]+) is outside its valid range (?P<range>[^;]+)",
            "{label} = {value} est hors de sa plage valide {range}",
        ),
        (
            r"the run has finished: press Play to run it again, or Reset",
            "l'essai est terminé : appuyez sur Lecture pour le rejouer, ou sur Remise à zéro",
        ),
        (
            r"The link holds values that could not be used: (?P<problems>.+)",
            "Le lien contient des valeurs inutilisables : {problems}",
        ),
        (r"(?P<label>\w+) = (?P<value>'[^;]*') is not a number", "{label} = {value} n'est pas un nombre"),
        (
            r"(?P<label>\w+) = (?P<value>'[^;]*') is not one of (?P<choices>[^;]+)",
            "{label} = {value} n'est pas l'un de {choices}",
        ),
        (
            r"Something went wrong on the server \((?P<kind>\w+)\); it has been logged\. The last good run stays: change a "
            r"control or reload the page\.",
            "Une erreur s'est produite sur le serveur ({kind}) ; elle a été consignée. Le dernier essai valide reste "
            "affiché : changez un réglage ou rechargez la page.",
        ),
        (
            r"the fusible plug melted at t = (?P<time>\S+) s \(oil at (?P<temperature>\S+) degC\): the oil drains and the "
            r"coupling stops transmitting torque",
            "le bouchon fusible a fondu à t = {time} s (huile à {temperature} °C) : l'huile se vide et le coupleur ne "
            "transmet plus de couple",
        ),
        (
            r"the motor's overload relay \(class (?P<kind>\S+), set at (?P<setting>\S+) A\) tripped at t = (?P<time>\S+) s "
            r"with the motor drawing (?P<current>\S+) A: the motor is off",
            "le relais de surcharge du moteur (classe {kind}, réglé à {setting} A) a déclenché à t = {time} s, le moteur "
            "absorbant {current} A : le moteur est arrêté",
        ),
        (
            r"fill (?P<fill>\S+) % is above the (?P<limit>\S+) % maximum: thermal expansion of the hot oil can overpressure "
            r"the casing",
            "le remplissage de {fill} % dépasse le maximum de {limit} % : la dilatation de l'huile chaude peut mettre le "
            "carter en surpression",
        ),
        (
            r"(?P<prefix>t = \S+ s, motor_on: )?the overload relay tripped and is still hot: it can be reset, and the motor "
            r"started, in about (?P<wait>\S+) s \(relay_class = (?P<kind>\S+)\)",
            "{prefix}le relais de surcharge a déclenché et est encore chaud : il pourra être réarmé, et le moteur démarré, "
            "dans environ {wait} s (relay_class = {kind})",
        ),
        (
            r"fill cannot be set after the fusible plug has melted; start a new run",
            "le remplissage ne peut plus changer une fois le bouchon fusible fondu ; lancez un nouvel essai",
        ),
    )
}
"""The messages a user of the dashboard meets, as (pattern of the English, translation), by language."""


def translate_message(text, language, labels=None):
    """``text``, an English message of the model or the dashboard, in ``language``; ``labels`` maps an input's
    English label to its label there.  A message the table does not know stays in English."""
    if language not in MESSAGES or not text:
        return text
    labels = labels or {}
    for pattern, template in MESSAGES[language]:
        match = re.fullmatch(pattern, text)
        if match:
            values = {name: value or "" for name, value in match.groupdict().items()}
            if "label" in values:
                values["label"] = labels.get(values["label"], values["label"])
            if "problems" in values:
                values["problems"] = translate_message(values["problems"], language, labels)
            return template.format(**values)
    if "; " in text:
        return "; ".join(translate_message(part, language, labels) for part in text.split("; "))
    return text
