<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>InputText</name>
    <message>
        <source>%1 (for the engineer: %2)</source>
        <translation>%1 (für den Ingenieur: %2)</translation>
    </message>
    <message>
        <source>Refused: this is not a serial number (it holds a control character or is longer than 256 characters). Scan the unit&apos;s label again.</source>
        <translation>Abgelehnt: Das ist keine Seriennummer (sie enthält ein Steuerzeichen oder ist länger als 256 Zeichen). Scannen Sie das Etikett des Prüflings erneut.</translation>
    </message>
    <message>
        <source>Refused: not a serial number of the units this station calibrates. Check the label, then scan again.</source>
        <translation>Abgelehnt: keine Seriennummer der Prüflinge, die diese Station kalibriert. Prüfen Sie das Etikett und scannen Sie erneut.</translation>
    </message>
    <message>
        <source>Refused: this serial number is already in slot %1.</source>
        <translation>Abgelehnt: Diese Seriennummer steht schon in Platz %1.</translation>
    </message>
    <message>
        <source>Slot %1: %2</source>
        <translation>Platz %1: %2</translation>
    </message>
    <message>
        <source>%1 serial numbers, but the fixture has %2 slots: clear the extra ones.</source>
        <translation>%1 Seriennummern, aber die Vorrichtung hat %2 Plätze: Löschen Sie die überzähligen.</translation>
    </message>
    <message>
        <source>The run profile cannot be used on this station. Call the engineer.</source>
        <translation>Das Prüfprofil kann an dieser Station nicht verwendet werden. Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>The station&apos;s settings cannot be used. Call the engineer.</source>
        <translation>Die Einstellungen der Station sind nicht verwendbar. Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>The run cannot start. Call the engineer.</source>
        <translation>Der Lauf kann nicht starten. Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>Slot %1: the unit&apos;s port did not open. Check the cable of slot %1, then press START again.</source>
        <translation>Platz %1: Der Anschluss des Prüflings ließ sich nicht öffnen. Prüfen Sie das Kabel von Platz %1 und drücken Sie dann erneut START.</translation>
    </message>
    <message>
        <source>The simulated station did not start. Call the engineer.</source>
        <translation>Die simulierte Station ist nicht gestartet. Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>The folder for the results cannot be created. Call the engineer.</source>
        <translation>Der Ordner für die Ergebnisse kann nicht angelegt werden. Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>This station needs an operator to answer its prompts. Call the engineer.</source>
        <translation>Diese Station braucht einen Bediener, der ihre Aufforderungen beantwortet. Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>The station cannot start the run. Call the engineer.</source>
        <translation>Die Station kann den Lauf nicht starten. Rufen Sie den Ingenieur.</translation>
    </message>
</context>
<context>
    <name>OperatorText</name>
    <message>
        <source>Run not started: the station could not start</source>
        <translation>Lauf nicht gestartet: Die Station konnte nicht starten</translation>
    </message>
    <message>
        <source>Run passed</source>
        <translation>Lauf bestanden</translation>
    </message>
    <message>
        <source>Run failed</source>
        <translation>Lauf nicht bestanden</translation>
    </message>
    <message>
        <source>Run aborted by the operator</source>
        <translation>Lauf vom Bediener abgebrochen</translation>
    </message>
    <message>
        <source>Run stopped: emergency stop</source>
        <translation>Lauf gestoppt: Not-Halt</translation>
    </message>
    <message>
        <source>Run stopped: the door was opened</source>
        <translation>Lauf gestoppt: Die Tür wurde geöffnet</translation>
    </message>
    <message>
        <source>Run stopped: the rate table stopped answering</source>
        <translation>Lauf gestoppt: Der Drehtisch antwortet nicht mehr</translation>
    </message>
    <message>
        <source>Run stopped: the results could not be stored</source>
        <translation>Lauf gestoppt: Die Ergebnisse konnten nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Run stopped by a station fault</source>
        <translation>Lauf durch eine Störung der Station gestoppt</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>NOT-HALT</translation>
    </message>
    <message>
        <source>DOOR OPEN</source>
        <translation>TÜR OFFEN</translation>
    </message>
    <message>
        <source>RUN ABORTED</source>
        <translation>LAUF ABGEBROCHEN</translation>
    </message>
    <message>
        <source>EVERY UNIT FAILED</source>
        <translation>ALLE PRÜFLINGE AUSGEFALLEN</translation>
    </message>
    <message>
        <source>STATION FAULT</source>
        <translation>STATIONSSTÖRUNG</translation>
    </message>
    <message>
        <source>The run&apos;s setup does not fit this station: call the engineer.</source>
        <translation>Die Einrichtung des Laufs passt nicht zu dieser Station: Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>The rate table does not answer: call the engineer.</source>
        <translation>Der Drehtisch antwortet nicht: Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>The rate table reported a drive fault: call the engineer.</source>
        <translation>Der Drehtisch meldet eine Antriebsstörung: Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>The emergency stop was pressed. Release it when it is safe.</source>
        <translation>Der Not-Halt wurde gedrückt. Entriegeln Sie ihn, wenn es sicher ist.</translation>
    </message>
    <message>
        <source>The door was opened. Close it before the next run.</source>
        <translation>Die Tür wurde geöffnet. Schließen Sie sie vor dem nächsten Lauf.</translation>
    </message>
    <message>
        <source>The table&apos;s watchdog stopped it: call the engineer.</source>
        <translation>Der Watchdog des Drehtischs hat ihn gestoppt: Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>The table did not settle: call the engineer.</source>
        <translation>Der Drehtisch hat sich nicht eingeschwungen: Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>A unit&apos;s cable or port failed: check the cables.</source>
        <translation>Kabel oder Anschluss eines Prüflings ist ausgefallen: Prüfen Sie die Kabel.</translation>
    </message>
    <message>
        <source>Aborted by the operator.</source>
        <translation>Vom Bediener abgebrochen.</translation>
    </message>
    <message>
        <source>Every unit on the fixture failed during the run.</source>
        <translation>Alle Prüflinge der Vorrichtung sind während des Laufs ausgefallen.</translation>
    </message>
    <message>
        <source>The results could not be stored: call the engineer.</source>
        <translation>Die Ergebnisse konnten nicht gespeichert werden: Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>An internal error stopped the run: call the engineer.</source>
        <translation>Ein interner Fehler hat den Lauf gestoppt: Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>The run stopped: call the engineer.</source>
        <translation>Der Lauf wurde gestoppt: Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>Too many frames lost: %1 % (at most %2 %). Check the unit&apos;s cable.</source>
        <translation>Zu viele Datenrahmen verloren: %1&#xa0;% (höchstens %2&#xa0;%). Prüfen Sie das Kabel des Prüflings.</translation>
    </message>
    <message>
        <source>Misalignment φ%1 %2° is beyond ±%3°.</source>
        <translation>Fehlausrichtung φ%1 %2° liegt außerhalb von ±%3°.</translation>
    </message>
    <message>
        <source>Scale error of gyro %1: %2 ppm is beyond ±%3 ppm.</source>
        <translation>Skalenfaktorfehler des Kreisels %1: %2 ppm liegt außerhalb von ±%3 ppm.</translation>
    </message>
    <message>
        <source>The measurement is too uncertain (±%1°, at most %2°): keep the station still and test again.</source>
        <translation>Die Messung ist zu unsicher (±%1°, höchstens %2°): Halten Sie die Station ruhig und prüfen Sie erneut.</translation>
    </message>
    <message>
        <source>Verification: %1° left after correction, more than %2°.</source>
        <translation>Verifikation: nach der Korrektur bleiben %1°, mehr als %2°.</translation>
    </message>
    <message>
        <source>Verification: scale error %1 ppm left after correction, beyond ±%2 ppm.</source>
        <translation>Verifikation: nach der Korrektur bleibt ein Skalenfaktorfehler von %1 ppm, außerhalb von ±%2 ppm.</translation>
    </message>
    <message>
        <source>Check %1: %2 %3 is beyond %4 %3.</source>
        <translation>Prüfung %1: %2 %3 liegt außerhalb von %4 %3.</translation>
    </message>
    <message>
        <source>Not tested: the station could not start.</source>
        <translation>Nicht geprüft: Die Station konnte nicht starten.</translation>
    </message>
    <message>
        <source>Not judged: the run ended first. %1</source>
        <translation>Nicht bewertet: Der Lauf endete vorher. %1</translation>
    </message>
    <message>
        <source>Not judged: the run ended before the results.</source>
        <translation>Nicht bewertet: Der Lauf endete vor den Ergebnissen.</translation>
    </message>
    <message>
        <source>All limits met</source>
        <translation>Alle Grenzwerte eingehalten</translation>
    </message>
    <message>
        <source>Failed during the run: %1</source>
        <translation>Während des Laufs ausgefallen: %1</translation>
    </message>
    <message>
        <source>The unit did not turn as the steps expect (M ill-conditioned, condition %1): check that the fixture was remounted at every prompt, then test again.</source>
        <translation>Der Prüfling hat sich nicht so gedreht, wie die Schritte es erwarten (M schlecht konditioniert, Konditionszahl %1): Prüfen Sie, dass die Vorrichtung bei jeder Aufforderung umgesetzt wurde, und prüfen Sie dann erneut.</translation>
    </message>
    <message>
        <source>infinite</source>
        <translation>unendlich</translation>
    </message>
    <message>
        <source>No alignment matrix could be computed: call the engineer.</source>
        <translation>Es konnte keine Ausrichtungsmatrix berechnet werden: Rufen Sie den Ingenieur.</translation>
    </message>
    <message numerus="yes">
        <source>Not every step was measured (%n of %1 missing): test again.</source>
        <translation>
            <numerusform>Nicht jeder Schritt wurde gemessen (%n von %1 fehlt): Prüfen Sie erneut.</numerusform>
            <numerusform>Nicht jeder Schritt wurde gemessen (%n von %1 fehlen): Prüfen Sie erneut.</numerusform>
        </translation>
    </message>
    <message>
        <source>Not every step was measured (no measurement at rest): test again.</source>
        <translation>Nicht jeder Schritt wurde gemessen (keine Messung in Ruhe): Prüfen Sie erneut.</translation>
    </message>
    <message>
        <source>The unit&apos;s port vanished during the run: check its cable and plug.</source>
        <translation>Der Anschluss des Prüflings ist während des Laufs verschwunden: Prüfen Sie Kabel und Stecker.</translation>
    </message>
    <message>
        <source>The unit&apos;s port closed during the run: check its cable and plug.</source>
        <translation>Der Anschluss des Prüflings wurde während des Laufs geschlossen: Prüfen Sie Kabel und Stecker.</translation>
    </message>
    <message>
        <source>The unit sent no data for %1 s: check its cable.</source>
        <translation>Der Prüfling hat %1 s lang keine Daten gesendet: Prüfen Sie sein Kabel.</translation>
    </message>
    <message>
        <source>The unit sent no data after step %1: check its cable.</source>
        <translation>Der Prüfling hat nach Schritt %1 keine Daten mehr gesendet: Prüfen Sie sein Kabel.</translation>
    </message>
    <message>
        <source>Gyro %1 is too noisy: %2 °/s at %3 s, the limit is %4 °/s at %5 °/s. Put the unit in the reject bin.</source>
        <translation>Kreisel %1 rauscht zu stark: %2 °/s bei %3 s, der Grenzwert ist %4 °/s bei %5 °/s. Legen Sie den Prüfling in den Ausschussbehälter.</translation>
    </message>
    <message>
        <source>Put %1 in the reject bin</source>
        <translation>Legen Sie %1 in den Ausschussbehälter</translation>
    </message>
    <message numerus="yes">
        <source>Put the %n FAIL units in the reject bin (slots %1)</source>
        <translation>
            <numerusform>Legen Sie den %n n. i. O.-Prüfling in den Ausschussbehälter (Platz %1)</numerusform>
            <numerusform>Legen Sie die %n n. i. O.-Prüflinge in den Ausschussbehälter (Plätze %1)</numerusform>
        </translation>
    </message>
    <message>
        <source>Scan the serial, then START</source>
        <translation>Seriennummer scannen, dann START drücken</translation>
    </message>
    <message numerus="yes">
        <source>Scan %n serials, then START</source>
        <translation>
            <numerusform>%n Seriennummer scannen, dann START drücken</numerusform>
            <numerusform>%n Seriennummern scannen, dann START drücken</numerusform>
        </translation>
    </message>
    <message>
        <source>Scan the next serial (slot %1), or START to test 1 unit</source>
        <translation>Nächste Seriennummer scannen (Platz %1) oder START, um 1 Prüfling zu prüfen</translation>
    </message>
    <message numerus="yes">
        <source>Scan the next serial (slot %1), or START to test %n units</source>
        <translation>
            <numerusform>Nächste Seriennummer scannen (Platz %1) oder START, um %n Prüfling zu prüfen</numerusform>
            <numerusform>Nächste Seriennummer scannen (Platz %1) oder START, um %n Prüflinge zu prüfen</numerusform>
        </translation>
    </message>
    <message>
        <source>Press START (or Enter) to test the unit</source>
        <translation>START (oder Enter) drücken, um den Prüfling zu prüfen</translation>
    </message>
    <message numerus="yes">
        <source>Press START (or Enter) to test %n units</source>
        <translation>
            <numerusform>START (oder Enter) drücken, um %n Prüfling zu prüfen</numerusform>
            <numerusform>START (oder Enter) drücken, um %n Prüflinge zu prüfen</numerusform>
        </translation>
    </message>
    <message>
        <source>Hands off – starting: checking the table and the units</source>
        <translation>Nicht berühren – Start: Drehtisch und Prüflinge werden geprüft</translation>
    </message>
    <message>
        <source>Hands off – measuring at rest</source>
        <translation>Nicht berühren – Messung in Ruhe</translation>
    </message>
    <message>
        <source>Hands off – table coming to rest</source>
        <translation>Nicht berühren – Drehtisch kommt zur Ruhe</translation>
    </message>
    <message>
        <source>Computing the results – hands off</source>
        <translation>Ergebnisse werden berechnet – nicht berühren</translation>
    </message>
    <message>
        <source>Hands off – stopping the table</source>
        <translation>Nicht berühren – Drehtisch wird gestoppt</translation>
    </message>
    <message>
        <source>Hands off – table turning</source>
        <translation>Nicht berühren – Drehtisch dreht</translation>
    </message>
    <message>
        <source> – %L1 s</source>
        <translation> – %L1 s</translation>
    </message>
    <message>
        <source>Test %1 again</source>
        <translation>%1 erneut prüfen</translation>
    </message>
    <message numerus="yes">
        <source>Test the %n units again</source>
        <translation>
            <numerusform>Den %n Prüfling erneut prüfen</numerusform>
            <numerusform>Die %n Prüflinge erneut prüfen</numerusform>
        </translation>
    </message>
    <message>
        <source>Passed – unload the fixture</source>
        <translation>Bestanden – Vorrichtung entladen</translation>
    </message>
    <message numerus="yes">
        <source>All %n passed – unload the fixture</source>
        <translation>
            <numerusform>%n bestanden – Vorrichtung entladen</numerusform>
            <numerusform>Alle %n bestanden – Vorrichtung entladen</numerusform>
        </translation>
    </message>
    <message>
        <source>  The table is stopped.</source>
        <translation>  Der Drehtisch steht.</translation>
    </message>
    <message>
        <source>Mount the fixture with %1 along the table axis (pointing up), then press Continue</source>
        <translation>Vorrichtung mit %1 nach oben (entlang der Tischachse) montieren, dann Weiter</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>Connecting</source>
        <translation>Verbindung wird aufgebaut</translation>
    </message>
    <message>
        <source>Checking the table and units</source>
        <translation>Drehtisch und Prüflinge werden geprüft</translation>
    </message>
    <message>
        <source>Measuring at rest</source>
        <translation>Messung in Ruhe</translation>
    </message>
    <message>
        <source>Table to rest, mount prompt</source>
        <translation>Drehtisch in Ruhe, Montageaufforderung</translation>
    </message>
    <message>
        <source>Table turning</source>
        <translation>Drehtisch dreht</translation>
    </message>
    <message>
        <source>Computing the results</source>
        <translation>Ergebnisse werden berechnet</translation>
    </message>
    <message>
        <source>Storing the results</source>
        <translation>Ergebnisse werden gespeichert</translation>
    </message>
    <message>
        <source>Stopping the table</source>
        <translation>Drehtisch wird gestoppt</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Gestoppt</translation>
    </message>
    <message>
        <source>Stopped by a fault</source>
        <translation>Durch eine Störung gestoppt</translation>
    </message>
    <message>
        <source>The gyro saturated (1 sample beyond its range).</source>
        <translation>Der Kreisel war übersteuert (1 Messwert außerhalb seines Messbereichs).</translation>
    </message>
    <message numerus="yes">
        <source>The gyro saturated (%n samples beyond its range).</source>
        <translation>
            <numerusform>Der Kreisel war übersteuert (%n Messwert außerhalb seines Messbereichs).</numerusform>
            <numerusform>Der Kreisel war übersteuert (%n Messwerte außerhalb seines Messbereichs).</numerusform>
        </translation>
    </message>
    <message>
        <source>The station lost 1 sample of this unit (it read too slowly): test again.</source>
        <translation>Die Station hat 1 Messwert dieses Prüflings verloren (sie hat zu langsam gelesen): Prüfen Sie erneut.</translation>
    </message>
    <message numerus="yes">
        <source>The station lost %n samples of this unit (it read too slowly): test again.</source>
        <translation>
            <numerusform>Die Station hat %n Messwert dieses Prüflings verloren (sie hat zu langsam gelesen): Prüfen Sie erneut.</numerusform>
            <numerusform>Die Station hat %n Messwerte dieses Prüflings verloren (sie hat zu langsam gelesen): Prüfen Sie erneut.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Too little data at rest (%n samples): check the unit&apos;s cable, then test again.</source>
        <translation>
            <numerusform>Zu wenige Daten in Ruhe (%n Messwert): Prüfen Sie das Kabel des Prüflings und prüfen Sie dann erneut.</numerusform>
            <numerusform>Zu wenige Daten in Ruhe (%n Messwerte): Prüfen Sie das Kabel des Prüflings und prüfen Sie dann erneut.</numerusform>
        </translation>
    </message>
    <message>
        <source>Hands off – table positioning the fixture</source>
        <translation>Nicht berühren – Drehtisch positioniert die Vorrichtung</translation>
    </message>
    <message>
        <source>The outer axis turns the fixture about %1, the inner axis held at %2°</source>
        <translation>Die äußere Achse dreht die Vorrichtung um %1, die innere Achse steht bei %2°</translation>
    </message>
    <message>
        <source>The inner axis turns the fixture about %1, the outer axis held at %2°</source>
        <translation>Die innere Achse dreht die Vorrichtung um %1, die äußere Achse steht bei %2°</translation>
    </message>
    <message>
        <source>about %1</source>
        <translation>um %1</translation>
    </message>
    <message>
        <source>outer axis</source>
        <translation>äußere Achse</translation>
    </message>
    <message>
        <source>outer axis %1°</source>
        <translation>äußere Achse %1°</translation>
    </message>
    <message>
        <source>inner axis</source>
        <translation>innere Achse</translation>
    </message>
    <message>
        <source>inner axis %1°</source>
        <translation>innere Achse %1°</translation>
    </message>
    <message>
        <source>Positioning the table</source>
        <translation>Drehtisch positioniert</translation>
    </message>
    <message>
        <source>The units did not settle at the chamber&apos;s temperature in time: call the engineer.</source>
        <translation>Die Einheiten haben die Kammertemperatur nicht rechtzeitig erreicht: Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>The temperature chamber raised an alarm or its door was opened: call the engineer.</source>
        <translation>Die Temperaturkammer hat Alarm gemeldet oder ihre Tür wurde geöffnet: Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>The temperature chamber does not answer: call the engineer.</source>
        <translation>Die Temperaturkammer antwortet nicht: Rufen Sie den Ingenieur.</translation>
    </message>
    <message>
        <source>Hands off – the chamber is bringing the units to temperature</source>
        <translation>Nicht berühren – die Kammer bringt die Einheiten auf Temperatur</translation>
    </message>
    <message>
        <source>no unit reading yet</source>
        <translation>noch keine Messung der Einheiten</translation>
    </message>
    <message>
        <source>units %1 to %2 °C</source>
        <translation>Einheiten %1 bis %2 °C</translation>
    </message>
    <message>
        <source>Soak %1 of %2 at %3 °C: chamber %4 °C, %5; stable %6 of %7 s; %8 to the timeout</source>
        <translation>Temperieren %1 von %2 bei %3 °C: Kammer %4 °C, %5; stabil %6 von %7 s; %8 bis zum Zeitlimit</translation>
    </message>
    <message>
        <source>Chamber soaking</source>
        <translation>Kammer temperiert</translation>
    </message>
</context>
<context>
    <name>OutboxMonitor</name>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 min</source>
        <translation>%1 min</translation>
    </message>
    <message>
        <source>%1 h %2 min</source>
        <translation>%1 h %2 min</translation>
    </message>
    <message>
        <source>%1 d %2 h</source>
        <translation>%1 d %2 h</translation>
    </message>
    <message>
        <source>all runs sent to the central database</source>
        <translation>alle Läufe an die zentrale Datenbank gesendet</translation>
    </message>
    <message>
        <source>1 run waiting</source>
        <translation>1 Lauf wartet</translation>
    </message>
    <message numerus="yes">
        <source>%n runs waiting</source>
        <translation>
            <numerusform>%n Lauf wartet</numerusform>
            <numerusform>%n Läufe warten</numerusform>
        </translation>
    </message>
    <message>
        <source>%1, oldest %2</source>
        <translation>%1, ältester seit %2</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>built-in profile “%1”</source>
        <translation>eingebautes Profil „%1“</translation>
    </message>
    <message>
        <source>Signed in</source>
        <translation>Angemeldet</translation>
    </message>
    <message>
        <source>Sign-in refused</source>
        <translation>Anmeldung abgelehnt</translation>
    </message>
    <message>
        <source>Signed out</source>
        <translation>Abgemeldet</translation>
    </message>
    <message>
        <source>User added</source>
        <translation>Benutzer angelegt</translation>
    </message>
    <message>
        <source>Password changed</source>
        <translation>Passwort geändert</translation>
    </message>
    <message>
        <source>Device settings</source>
        <translation>Geräteeinstellungen</translation>
    </message>
    <message>
        <source>Profile for runs</source>
        <translation>Profil für die Läufe</translation>
    </message>
</context>
<context>
    <name>StepText</name>
    <message>
        <source>Static capture</source>
        <translation>Statische Erfassung</translation>
    </message>
    <message>
        <source>Calibrate about %1 at %2 °/s</source>
        <translation>Kalibrieren um %1 bei %2 °/s</translation>
    </message>
    <message>
        <source>Verify about %1 at %2 °/s</source>
        <translation>Verifizieren um %1 bei %2 °/s</translation>
    </message>
</context>
<context>
    <name>imualign::ui::AllanPlot</name>
    <message>
        <source>No static capture yet</source>
        <translation>Noch keine statische Erfassung</translation>
    </message>
    <message>
        <source>gyro %1</source>
        <translation>Kreisel %1</translation>
    </message>
    <message>
        <source>ARW %1 deg/√h
BI %2 deg/h</source>
        <translation>ARW %1 °/√h
BI %2 °/h</translation>
    </message>
    <message>
        <source>averaging time τ (s)</source>
        <translation>Mittelungszeit τ (s)</translation>
    </message>
    <message>
        <source>Allan deviation (deg/s)</source>
        <translation>Allan-Abweichung (°/s)</translation>
    </message>
    <message>
        <source>fitted terms: ARW, bias instability, RRW</source>
        <translation>angepasste Terme: ARW, Bias-Instabilität, RRW</translation>
    </message>
    <message>
        <source>fitted model (sum)</source>
        <translation>angepasstes Modell (Summe)</translation>
    </message>
    <message>
        <source>averaging time</source>
        <translation>Mittelungszeit</translation>
    </message>
    <message>
        <source>noise limit</source>
        <translation>Rauschgrenze</translation>
    </message>
    <message>
        <source>bars: 68.3 % confidence interval</source>
        <translation>Balken: 68,3-%-Konfidenzintervall</translation>
    </message>
</context>
<context>
    <name>imualign::ui::AuditPage</name>
    <message>
        <source>Audit log</source>
        <translation>Audit-Protokoll</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>Event</source>
        <translation>Ereignis</translation>
    </message>
    <message>
        <source>Who</source>
        <translation>Wer</translation>
    </message>
    <message>
        <source>What</source>
        <translation>Was</translation>
    </message>
    <message>
        <source>Sign in as an engineer to read the audit log.</source>
        <translation>Melden Sie sich als Ingenieur an, um das Audit-Protokoll zu lesen.</translation>
    </message>
    <message numerus="yes">
        <source>The newest %n event(s) of %1, newest first. Station-level events are also sent to the line&apos;s central database.</source>
        <translation>
            <numerusform>Das neueste Ereignis von %1 (%n), das neueste zuerst. Ereignisse der Station werden auch an die zentrale Datenbank der Linie gesendet.</numerusform>
            <numerusform>Die neuesten %n Ereignisse von %1, das neueste zuerst. Ereignisse der Station werden auch an die zentrale Datenbank der Linie gesendet.</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot read the audit log: %1</source>
        <translation>Das Audit-Protokoll kann nicht gelesen werden: %1</translation>
    </message>
</context>
<context>
    <name>imualign::ui::BudgetForm</name>
    <message>
        <source>No result</source>
        <translation>Kein Ergebnis</translation>
    </message>
    <message>
        <source>%1 deg</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Misalignment budget</source>
        <translation>Fehlausrichtungsbudget</translation>
    </message>
    <message>
        <source>Article eq. 1-4, Example 1: an ADIS16485 on 6 mm × 6 mm ledges, 2 mm screws through 2.85 mm holes, 0.2 mm ledge height tolerance.</source>
        <translation>Artikel Gl. 1–4, Beispiel 1: ein ADIS16485 auf 6 mm × 6 mm Auflagen, 2-mm-Schrauben durch 2,85-mm-Bohrungen, 0,2 mm Toleranz der Auflagenhöhe.</translation>
    </message>
    <message>
        <source>Load Example 1</source>
        <translation>Beispiel 1 laden</translation>
    </message>
    <message>
        <source>Mounting</source>
        <translation>Montage</translation>
    </message>
    <message>
        <source>IMU misalignment Ψ_IMU</source>
        <translation>Fehlausrichtung der IMU Ψ_IMU</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Ledge height variation H2 − H1</source>
        <translation>Höhenunterschied der Auflagen H2 − H1</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>Package width W</source>
        <translation>Gehäusebreite W</translation>
    </message>
    <message>
        <source>Package length L</source>
        <translation>Gehäuselänge L</translation>
    </message>
    <message>
        <source>Ledge width W1</source>
        <translation>Auflagenbreite W1</translation>
    </message>
    <message>
        <source>Hole diameter D_H</source>
        <translation>Bohrungsdurchmesser D_H</translation>
    </message>
    <message>
        <source>Screw diameter D_M</source>
        <translation>Schraubendurchmesser D_M</translation>
    </message>
    <message>
        <source>Hole spacing, side a</source>
        <translation>Lochabstand, Seite a</translation>
    </message>
    <message>
        <source>Hole spacing, side b</source>
        <translation>Lochabstand, Seite b</translation>
    </message>
    <message>
        <source>= W</source>
        <translation>= W</translation>
    </message>
    <message>
        <source>L empty: the package is square (L = W). R_S = √(a² + b²) / 2.</source>
        <translation>L leer: Das Gehäuse ist quadratisch (L = W). R_S = √(a² + b²) / 2.</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>x-axis skew ψx (eq. 2)</source>
        <translation>Schiefstellung der x-Achse ψx (Gl. 2)</translation>
    </message>
    <message>
        <source>y-axis skew ψy (eq. 3)</source>
        <translation>Schiefstellung der y-Achse ψy (Gl. 3)</translation>
    </message>
    <message>
        <source>screw radius R_S</source>
        <translation>Schraubenradius R_S</translation>
    </message>
    <message>
        <source>z-axis skew ψz (eq. 4)</source>
        <translation>Schiefstellung der z-Achse ψz (Gl. 4)</translation>
    </message>
    <message>
        <source>system Ψ_SYS</source>
        <translation>System Ψ_SYS</translation>
    </message>
    <message>
        <source>IMU Ψ_IMU</source>
        <translation>IMU Ψ_IMU</translation>
    </message>
    <message>
        <source>total Ψ_T (eq. 1)</source>
        <translation>gesamt Ψ_T (Gl. 1)</translation>
    </message>
    <message>
        <source>Eq. 4 uses the radial clearance (D_H − D_M)/2, as the article&apos;s own worked example does (its typeset form gives 3.64 deg). The article rounds ψz to 0.8 deg and prints 1.28 deg; unrounded the total is 1.30 deg.</source>
        <translation>Gl. 4 verwendet das radiale Spiel (D_H − D_M)/2, wie das Rechenbeispiel des Artikels selbst (seine gesetzte Formel ergibt 3,64°). Der Artikel rundet ψz auf 0,8° und gibt 1,28° an; ungerundet ist die Summe 1,30°.</translation>
    </message>
    <message>
        <source>Contributions</source>
        <translation>Beiträge</translation>
    </message>
    <message>
        <source>%1 mm must exceed the screw diameter D_M %2 mm (the clearance must be &gt; 0)</source>
        <translation>%1 mm muss größer sein als der Schraubendurchmesser D_M %2 mm (das Spiel muss &gt; 0 sein)</translation>
    </message>
    <message>
        <source>%1 mm must exceed the ledge width W1 %2 mm</source>
        <translation>%1 mm muss größer sein als die Auflagenbreite W1 %2 mm</translation>
    </message>
    <message>
        <source>atan(dH / (W − W1))</source>
        <translation>atan(dH / (W − W1))</translation>
    </message>
    <message>
        <source>atan(dH / (L − W1))</source>
        <translation>atan(dH / (L − W1))</translation>
    </message>
    <message>
        <source>√(a² + b²) / 2</source>
        <translation>√(a² + b²) / 2</translation>
    </message>
    <message>
        <source>2 atan(((D_H − D_M)/2) / (2 R_S))</source>
        <translation>2 atan(((D_H − D_M)/2) / (2 R_S))</translation>
    </message>
    <message>
        <source>largest of the three</source>
        <translation>die größte der drei</translation>
    </message>
    <message>
        <source>data sheet</source>
        <translation>Datenblatt</translation>
    </message>
    <message>
        <source>√(Ψ_IMU² + Ψ_SYS²)</source>
        <translation>√(Ψ_IMU² + Ψ_SYS²)</translation>
    </message>
    <message>
        <source>Ψ_T = —</source>
        <translation>Ψ_T = —</translation>
    </message>
    <message>
        <source>No result: correct the field marked in red.</source>
        <translation>Kein Ergebnis: Korrigieren Sie das rot markierte Feld.</translation>
    </message>
    <message>
        <source>No result: %1</source>
        <translation>Kein Ergebnis: %1</translation>
    </message>
    <message>
        <source>atan(%1 / (%2 − %3))</source>
        <translation>atan(%1 / (%2 − %3))</translation>
    </message>
    <message>
        <source>atan(%1 / (%2 − %3))%4</source>
        <translation>atan(%1 / (%2 − %3))%4</translation>
    </message>
    <message>
        <source>  [L = W]</source>
        <translation>  [L = W]</translation>
    </message>
    <message>
        <source>√(%1² + %2²) / 2</source>
        <translation>√(%1² + %2²) / 2</translation>
    </message>
    <message>
        <source>2 atan(((%1 − %2)/2) / (2 R_S))</source>
        <translation>2 atan(((%1 − %2)/2) / (2 R_S))</translation>
    </message>
    <message>
        <source>largest of the three (%1)</source>
        <translation>die größte der drei (%1)</translation>
    </message>
    <message>
        <source>Ψ_T = %1 deg</source>
        <translation>Ψ_T = %1°</translation>
    </message>
    <message>
        <source>ψx</source>
        <translation>ψx</translation>
    </message>
    <message>
        <source>ψy</source>
        <translation>ψy</translation>
    </message>
    <message>
        <source>ψz</source>
        <translation>ψz</translation>
    </message>
    <message>
        <source>Ψ_IMU</source>
        <translation>Ψ_IMU</translation>
    </message>
    <message>
        <source>Ψ_T</source>
        <translation>Ψ_T</translation>
    </message>
    <message>
        <source>Total misalignment after installation; the system&apos;s part is governed by the %1 axis.</source>
        <translation>Gesamte Fehlausrichtung nach dem Einbau; der Anteil des Systems wird von der %1-Achse bestimmt.</translation>
    </message>
</context>
<context>
    <name>imualign::ui::CalculatorsPage</name>
    <message>
        <source>Misalignment budget</source>
        <translation>Fehlausrichtungsbudget</translation>
    </message>
    <message>
        <source>Maneuver requirement</source>
        <translation>Anforderung an das Manöver</translation>
    </message>
    <message>
        <source>Averaging time</source>
        <translation>Mittelungszeit</translation>
    </message>
</context>
<context>
    <name>imualign::ui::DesignPage</name>
    <message>
        <source>Profile designer</source>
        <translation>Profilentwurf</translation>
    </message>
    <message>
        <source>The calibration profile that meets an accuracy goal on a station in the least table time (imualign plan --design-profile).</source>
        <translation>Das Kalibrierprofil, das ein Genauigkeitsziel an einer Station in der kürzesten Drehtischzeit erreicht (imualign plan --design-profile).</translation>
    </message>
    <message>
        <source>Default goal</source>
        <translation>Standardziel</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Station and goal</source>
        <translation>Station und Ziel</translation>
    </message>
    <message>
        <source>station file (empty: the built-in simulated station)</source>
        <translation>Stationsdatei (leer: die eingebaute simulierte Station)</translation>
    </message>
    <message>
        <source>Station file</source>
        <translation>Stationsdatei</translation>
    </message>
    <message>
        <source>Alignment accuracy goal Ψ_T</source>
        <translation>Ziel der Ausrichtungsgenauigkeit Ψ_T</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Noise ratio k</source>
        <translation>Rauschverhältnis k</translation>
    </message>
    <message>
        <source>× below the goal</source>
        <translation>× unter dem Ziel</translation>
    </message>
    <message>
        <source>Gyro noise</source>
        <translation>Kreiselrauschen</translation>
    </message>
    <message>
        <source>White noise of an angle random walk</source>
        <translation>Weißes Rauschen eines Winkel-Random-Walks</translation>
    </message>
    <message>
        <source>A static recording of a unit of the type (deg/s)</source>
        <translation>Eine statische Aufzeichnung eines Prüflings dieses Typs (°/s)</translation>
    </message>
    <message>
        <source>Angle random walk N</source>
        <translation>Winkel-Random-Walk N</translation>
    </message>
    <message>
        <source>deg/√h</source>
        <translation>°/√h</translation>
    </message>
    <message>
        <source>recording file</source>
        <translation>Aufzeichnungsdatei</translation>
    </message>
    <message>
        <source>Static recording</source>
        <translation>Statische Aufzeichnung</translation>
    </message>
    <message>
        <source>Sample rate</source>
        <translation>Abtastrate</translation>
    </message>
    <message>
        <source>Hz</source>
        <translation>Hz</translation>
    </message>
    <message>
        <source>Column</source>
        <translation>Spalte</translation>
    </message>
    <message>
        <source>1-based</source>
        <translation>ab 1 gezählt</translation>
    </message>
    <message>
        <source>Options</source>
        <translation>Optionen</translation>
    </message>
    <message>
        <source>Calibration windows sized by the goal alone</source>
        <translation>Kalibrierfenster nur nach dem Ziel bemessen</translation>
    </message>
    <message>
        <source>Calibration windows as quiet as the default profile&apos;s</source>
        <translation>Kalibrierfenster so rauscharm wie die des Standardprofils</translation>
    </message>
    <message>
        <source>Calibration windows as quiet as the short profile&apos;s</source>
        <translation>Kalibrierfenster so rauscharm wie die des Kurzprofils</translation>
    </message>
    <message>
        <source>Whole table revolutions in every window</source>
        <translation>Ganze Drehtischumdrehungen in jedem Fenster</translation>
    </message>
    <message>
        <source>Operator time per mount prompt</source>
        <translation>Bedienerzeit je Montageaufforderung</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>Design</source>
        <translation>Entwerfen</translation>
    </message>
    <message>
        <source>Designed profile</source>
        <translation>Entworfenes Profil</translation>
    </message>
    <message>
        <source>rate (every axis)</source>
        <translation>Drehrate (jede Achse)</translation>
    </message>
    <message>
        <source>ramps ~ w, averaging ~ 1 / w²</source>
        <translation>Rampen ~ w, Mittelung ~ 1 / w²</translation>
    </message>
    <message>
        <source>calibration window</source>
        <translation>Kalibrierfenster</translation>
    </message>
    <message>
        <source>+ - - + per axis</source>
        <translation>+ - - + je Achse</translation>
    </message>
    <message>
        <source>verification window</source>
        <translation>Verifikationsfenster</translation>
    </message>
    <message>
        <source>+ - per axis</source>
        <translation>+ - je Achse</translation>
    </message>
    <message>
        <source>static capture</source>
        <translation>statische Erfassung</translation>
    </message>
    <message>
        <source>ramps</source>
        <translation>Rampen</translation>
    </message>
    <message>
        <source>|Δw| / a</source>
        <translation>|Δw| / a</translation>
    </message>
    <message>
        <source>settles</source>
        <translation>Einschwingen</translation>
    </message>
    <message>
        <source>averaging</source>
        <translation>Mittelung</translation>
    </message>
    <message>
        <source>prompts</source>
        <translation>Aufforderungen</translation>
    </message>
    <message>
        <source>predicted table time</source>
        <translation>vorhergesagte Drehtischzeit</translation>
    </message>
    <message>
        <source>the engine&apos;s physical minimum</source>
        <translation>physikalisches Minimum des Ablaufs</translation>
    </message>
    <message>
        <source>Save profile…</source>
        <translation>Profil speichern…</translation>
    </message>
    <message>
        <source>Recording: required (choose a static recording, or use an angle random walk)</source>
        <translation>Aufzeichnung: erforderlich (wählen Sie eine statische Aufzeichnung oder verwenden Sie einen Winkel-Random-Walk)</translation>
    </message>
    <message>
        <source>Recording: no white-noise part in its Allan deviation to size from</source>
        <translation>Aufzeichnung: Ihre Allan-Abweichung hat keinen Anteil weißen Rauschens, nach dem bemessen werden kann</translation>
    </message>
    <message>
        <source>Recording: %1</source>
        <translation>Aufzeichnung: %1</translation>
    </message>
    <message>
        <source>must be &lt; 90</source>
        <translation>muss &lt; 90 sein</translation>
    </message>
    <message>
        <source>Correct the fields marked in red.</source>
        <translation>Korrigieren Sie die rot markierten Felder.</translation>
    </message>
    <message>
        <source>No profile meets the goal: %1</source>
        <translation>Kein Profil erreicht das Ziel: %1</translation>
    </message>
    <message>
        <source>Station: %1</source>
        <translation>Station: %1</translation>
    </message>
    <message>
        <source>%1 s of table time</source>
        <translation>%1 s Drehtischzeit</translation>
    </message>
    <message>
        <source>%1 windows on 3 mounts; save the profile to run it.</source>
        <translation>%1 Fenster in 3 Montagen; speichern Sie das Profil, um es zu verwenden.</translation>
    </message>
    <message>
        <source>%1 deg/s</source>
        <translation>%1 °/s</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 × %2 s = %3 s</source>
        <translation>%1 × %2 s = %3 s</translation>
    </message>
    <message>
        <source>No design</source>
        <translation>Kein Entwurf</translation>
    </message>
    <message>
        <source>Cannot write &apos;%1&apos;: %2</source>
        <translation>„%1“ kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>Saved to %1; it loads with imualign run --profile FILE.</source>
        <translation>Gespeichert in %1; es wird mit imualign run --profile DATEI geladen.</translation>
    </message>
    <message>
        <source>Save the designed profile</source>
        <translation>Entworfenes Profil speichern</translation>
    </message>
    <message>
        <source>Profiles (*.json)</source>
        <translation>Profile (*.json)</translation>
    </message>
</context>
<context>
    <name>imualign::ui::DevicePanel</name>
    <message>
        <source>Devices</source>
        <translation>Geräte</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Central database: checking…</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Zentrale Datenbank: wird geprüft…</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Rate table: connecting…</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Drehtisch: Verbindung wird aufgebaut…</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Rate table: NOT ANSWERING — %1</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Drehtisch: ANTWORTET NICHT — %1</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Slot %1: opening the port…</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Platz %1: Anschluss wird geöffnet…</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Slot %1: not in use</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Platz %1: nicht belegt</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Slot %1: idle</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Platz %1: bereit</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; Slot %1: streaming %L2/s, %L3 dropped</source>
        <translation>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; Platz %1: sendet %L2/s, %L3 verloren</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Slot %1: %2</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Platz %1: %2</translation>
    </message>
    <message>
        <source>port vanished</source>
        <translation>Anschluss verschwunden</translation>
    </message>
    <message>
        <source>silent</source>
        <translation>stumm</translation>
    </message>
    <message>
        <source>not open</source>
        <translation>nicht geöffnet</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Rate table: idle</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Drehtisch: bereit</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Slot %1: closed after the run, %2</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Platz %1: nach dem Lauf geschlossen, %2</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Rate table: not connected</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Drehtisch: nicht verbunden</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; Rate table: stopped</source>
        <translation>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; Drehtisch: steht</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Rate table: NOT ANSWERING — the stop was not confirmed: %1</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Drehtisch: ANTWORTET NICHT — der Stopp wurde nicht bestätigt: %1</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Rate table: DID NOT CONFIRM THE STOP — %1</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Drehtisch: STOPP NICHT BESTÄTIGT — %1</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Central database: not configured</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Zentrale Datenbank: nicht eingerichtet</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Central database: %1</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Zentrale Datenbank: %1</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Central database: all runs sent</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Zentrale Datenbank: alle Läufe gesendet</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:%1&apos;&gt;●&lt;/span&gt; Central database: &lt;b&gt;%2&lt;/b&gt;</source>
        <translation>&lt;span style=&apos;color:%1&apos;&gt;●&lt;/span&gt; Zentrale Datenbank: &lt;b&gt;%2&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;span style=&apos;font-size:11pt; color:#52606d&apos;&gt;last error: %1&lt;/span&gt;</source>
        <translation>&lt;br&gt;&lt;span style=&apos;font-size:11pt; color:#52606d&apos;&gt;letzter Fehler: %1&lt;/span&gt;</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Chamber: connecting…</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Klimakammer: Verbindung wird aufgebaut…</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Chamber: not used by this profile</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Klimakammer: von diesem Profil nicht verwendet</translation>
    </message>
    <message>
        <source>%1 · map %2</source>
        <translation>%1 · Zuordnung %2</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Chamber: idle</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Klimakammer: bereit</translation>
    </message>
    <message>
        <source>DOOR OPEN</source>
        <translation>TÜR OFFEN</translation>
    </message>
    <message>
        <source>OVER-TEMPERATURE LIMIT</source>
        <translation>ÜBERTEMPERATURGRENZE</translation>
    </message>
    <message>
        <source>UNDER-TEMPERATURE LIMIT</source>
        <translation>UNTERTEMPERATURGRENZE</translation>
    </message>
    <message>
        <source>ALARM %1</source>
        <translation>ALARM %1</translation>
    </message>
    <message>
        <source>ALARM</source>
        <translation>ALARM</translation>
    </message>
    <message>
        <source>%1 °C, set point %2 °C, %3, %4</source>
        <translation>%1 °C, Sollwert %2 °C, %3, %4</translation>
    </message>
    <message>
        <source>ramp %1 °C/min</source>
        <translation>Rampe %1 °C/min</translation>
    </message>
    <message>
        <source>no ramp</source>
        <translation>keine Rampe</translation>
    </message>
    <message>
        <source>running</source>
        <translation>läuft</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>gestoppt</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; Chamber: %1, door closed</source>
        <translation>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; Klimakammer: %1, Tür geschlossen</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Chamber: &lt;b&gt;%1&lt;/b&gt; — %2</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Klimakammer: &lt;b&gt;%1&lt;/b&gt; — %2</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Chamber: &lt;b&gt;FAULT&lt;/b&gt; — %1</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Klimakammer: &lt;b&gt;STÖRUNG&lt;/b&gt; — %1</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; Chamber: sent to its safe set point</source>
        <translation>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; Klimakammer: auf ihren sicheren Sollwert gesetzt</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Chamber: &lt;b&gt;SAFE STATE FAILED&lt;/b&gt; — %1</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Klimakammer: &lt;b&gt;SICHERER ZUSTAND FEHLGESCHLAGEN&lt;/b&gt; — %1</translation>
    </message>
</context>
<context>
    <name>imualign::ui::EngineerSession</name>
    <message>
        <source>Too many wrong passwords: sign-in is locked for %1 s more.</source>
        <translation>Zu viele falsche Passwörter: Die Anmeldung ist noch %1 s gesperrt.</translation>
    </message>
    <message>
        <source>Enter your user name.</source>
        <translation>Geben Sie Ihren Benutzernamen ein.</translation>
    </message>
    <message>
        <source>No engineer is set up on this station. Add one with: imualign db user add NAME --role engineer --db %1</source>
        <translation>An dieser Station ist kein Ingenieur eingerichtet. Legen Sie einen an mit: imualign db user add NAME --role engineer --db %1</translation>
    </message>
    <message>
        <source>Wrong user name or password. Sign-in is locked for %1 s.</source>
        <translation>Falscher Benutzername oder falsches Passwort. Die Anmeldung ist für %1 s gesperrt.</translation>
    </message>
    <message numerus="yes">
        <source>Wrong user name or password (%n attempt(s) left before a %1 s lockout).</source>
        <translation>
            <numerusform>Falscher Benutzername oder falsches Passwort (noch %n Versuch bis zu einer Sperre von %1 s).</numerusform>
            <numerusform>Falscher Benutzername oder falsches Passwort (noch %n Versuche bis zu einer Sperre von %1 s).</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot check the password: %1</source>
        <translation>Das Passwort kann nicht geprüft werden: %1</translation>
    </message>
    <message>
        <source>Sign in as an engineer first.</source>
        <translation>Melden Sie sich zuerst als Ingenieur an.</translation>
    </message>
</context>
<context>
    <name>imualign::ui::EngineeringView</name>
    <message>
        <source>Profile</source>
        <translation>Profil</translation>
    </message>
    <message>
        <source>Device settings</source>
        <translation>Geräteeinstellungen</translation>
    </message>
    <message>
        <source>Audit log</source>
        <translation>Audit-Protokoll</translation>
    </message>
    <message>
        <source>Signed in as %1 (engineer). Changes are recorded in the audit log.</source>
        <translation>Angemeldet als %1 (Ingenieur). Änderungen werden im Audit-Protokoll aufgezeichnet.</translation>
    </message>
</context>
<context>
    <name>imualign::ui::HistoryView</name>
    <message>
        <source>Run history</source>
        <translation>Laufverlauf</translation>
    </message>
    <message>
        <source>no results database</source>
        <translation>keine Ergebnisdatenbank</translation>
    </message>
    <message>
        <source>results database %1</source>
        <translation>Ergebnisdatenbank %1</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <source>Serial</source>
        <translation>Seriennummer</translation>
    </message>
    <message>
        <source>part of a serial</source>
        <translation>Teil einer Seriennummer</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Gestartet</translation>
    </message>
    <message>
        <source>Only runs started on these UTC dates (both days included)</source>
        <translation>Nur Läufe, die an diesen UTC-Tagen gestartet wurden (beide Tage eingeschlossen)</translation>
    </message>
    <message>
        <source>UTC dates, both days included</source>
        <translation>UTC-Tage, beide eingeschlossen</translation>
    </message>
    <message>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Urteil</translation>
    </message>
    <message>
        <source>Any</source>
        <translation>Alle</translation>
    </message>
    <message>
        <source>Pass</source>
        <translation>i. O.</translation>
    </message>
    <message>
        <source>Fail</source>
        <translation>n. i. O.</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>Aborted</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <source>Pass, Fail, Error: runs with a unit of that verdict (the unit of the serial, when one is given). Aborted: runs that were aborted.</source>
        <translation>i. O., n. i. O., Fehler: Läufe mit einem Prüfling dieses Urteils (dem Prüfling der Seriennummer, wenn eine angegeben ist). Abgebrochen: abgebrochene Läufe.</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>Station</translation>
    </message>
    <message>
        <source>All stations</source>
        <translation>Alle Stationen</translation>
    </message>
    <message>
        <source>Dismiss</source>
        <translation>Ausblenden</translation>
    </message>
    <message>
        <source>Show more</source>
        <translation>Mehr anzeigen</translation>
    </message>
    <message>
        <source>Export matrix…</source>
        <translation>Matrix exportieren…</translation>
    </message>
    <message>
        <source>The selected unit&apos;s M⁻¹ as JSON, CSV or a C header, as `imualign db export` writes it</source>
        <translation>M⁻¹ des gewählten Prüflings als JSON, CSV oder C-Header, wie `imualign db export` sie schreibt</translation>
    </message>
    <message>
        <source>Certificate PDF…</source>
        <translation>Zertifikat-PDF…</translation>
    </message>
    <message>
        <source>The selected unit&apos;s calibration certificate, as `imualign report unit` writes it</source>
        <translation>Das Kalibrierzertifikat des gewählten Prüflings, wie `imualign report unit` es schreibt</translation>
    </message>
    <message>
        <source>Run report PDF…</source>
        <translation>Laufbericht-PDF…</translation>
    </message>
    <message>
        <source>The run&apos;s report, as `imualign report run` writes it</source>
        <translation>Der Bericht des Laufs, wie `imualign report run` ihn schreibt</translation>
    </message>
    <message>
        <source>No runs to show.</source>
        <translation>Keine Läufe anzuzeigen.</translation>
    </message>
    <message>
        <source>Cannot find the results database: %1</source>
        <translation>Die Ergebnisdatenbank ist nicht zu finden: %1</translation>
    </message>
    <message>
        <source>The results database %1 is gone: it was there at the last refresh (moved, renamed or removed?)</source>
        <translation>Die Ergebnisdatenbank %1 ist verschwunden: Beim letzten Aktualisieren war sie noch da (verschoben, umbenannt oder gelöscht?)</translation>
    </message>
    <message>
        <source>No runs yet.
The results database %1 does not exist: the first run creates it.</source>
        <translation>Noch keine Läufe.
Die Ergebnisdatenbank %1 existiert nicht: Der erste Lauf legt sie an.</translation>
    </message>
    <message>
        <source>No runs</source>
        <translation>Keine Läufe</translation>
    </message>
    <message>
        <source>Loading…</source>
        <translation>Wird geladen…</translation>
    </message>
    <message>
        <source>Cannot read the results database: %1</source>
        <translation>Die Ergebnisdatenbank kann nicht gelesen werden: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n run(s)</source>
        <translation>
            <numerusform>%n Lauf</numerusform>
            <numerusform>%n Läufe</numerusform>
        </translation>
    </message>
    <message>
        <source>Showing %1 of %2 runs</source>
        <translation>%1 von %2 Läufen angezeigt</translation>
    </message>
    <message>
        <source>Show run</source>
        <translation>Lauf anzeigen</translation>
    </message>
    <message>
        <source>Select a run to see its units, matrices and steps.</source>
        <translation>Wählen Sie einen Lauf, um seine Prüflinge, Matrizen und Schritte zu sehen.</translation>
    </message>
    <message>
        <source>No run matches the filters.</source>
        <translation>Kein Lauf passt zu den Filtern.</translation>
    </message>
    <message>
        <source>The run could not be read.</source>
        <translation>Der Lauf konnte nicht gelesen werden.</translation>
    </message>
    <message>
        <source>%1 did not pass (%2): only a passing unit&apos;s M⁻¹ is exported.</source>
        <translation>%1 hat nicht bestanden (%2): Nur die M⁻¹ eines bestandenen Prüflings wird exportiert.</translation>
    </message>
    <message>
        <source> Reason: %1</source>
        <translation> Grund: %1</translation>
    </message>
    <message>
        <source>%1 has no matrix in this run.</source>
        <translation>%1 hat in diesem Lauf keine Matrix.</translation>
    </message>
    <message>
        <source>no results database: %1</source>
        <translation>keine Ergebnisdatenbank: %1</translation>
    </message>
    <message>
        <source>run %1 is no longer in %2</source>
        <translation>Lauf %1 ist nicht mehr in %2</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Export matrix</source>
        <translation>Matrix exportieren</translation>
    </message>
    <message>
        <source>%1: run %2 has no unit in slot %3</source>
        <translation>%1: Lauf %2 hat keinen Prüfling in Platz %3</translation>
    </message>
    <message>
        <source>%1: %2 did not pass in run %3 (%4): only a passing unit&apos;s M⁻¹ is exported</source>
        <translation>%1: %2 hat in Lauf %3 nicht bestanden (%4): Nur die M⁻¹ eines bestandenen Prüflings wird exportiert</translation>
    </message>
    <message>
        <source>%1: %2 has no matrix in run %3</source>
        <translation>%1: %2 hat in Lauf %3 keine Matrix</translation>
    </message>
    <message>
        <source>%1: cannot write &apos;%2&apos;: %3</source>
        <translation>%1: „%2“ kann nicht geschrieben werden: %3</translation>
    </message>
    <message>
        <source>Wrote %1: M⁻¹ of %2 (run %3) as %4.</source>
        <translation>%1 geschrieben: M⁻¹ von %2 (Lauf %3) als %4.</translation>
    </message>
    <message>
        <source>Certificate</source>
        <translation>Zertifikat</translation>
    </message>
    <message numerus="yes">
        <source>Wrote %1 (%n page(s)): certificate of %2, run %3.</source>
        <translation>
            <numerusform>%1 geschrieben (%n Seite): Zertifikat von %2, Lauf %3.</numerusform>
            <numerusform>%1 geschrieben (%n Seiten): Zertifikat von %2, Lauf %3.</numerusform>
        </translation>
    </message>
    <message>
        <source>Run report</source>
        <translation>Laufbericht</translation>
    </message>
    <message numerus="yes">
        <source>Wrote %1 (%n page(s)): report of run %2.</source>
        <translation>
            <numerusform>%1 geschrieben (%n Seite): Bericht von Lauf %2.</numerusform>
            <numerusform>%1 geschrieben (%n Seiten): Bericht von Lauf %2.</numerusform>
        </translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>C header (*.h)</source>
        <translation>C-Header (*.h)</translation>
    </message>
    <message>
        <source>Export the M⁻¹ of %1</source>
        <translation>M⁻¹ von %1 exportieren</translation>
    </message>
    <message>
        <source>Certificate of %1</source>
        <translation>Zertifikat von %1</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Report of run %1</source>
        <translation>Bericht von Lauf %1</translation>
    </message>
</context>
<context>
    <name>imualign::ui::InstructionBand</name>
    <message>
        <source>Continue</source>
        <translation>Weiter</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Continuing…</source>
        <translation>Wird fortgesetzt…</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>Acknowledge: the band shows the next action again</source>
        <translation>Quittieren: Die Leiste zeigt wieder den nächsten Schritt</translation>
    </message>
    <message>
        <source>In simulation the simulated operator continues</source>
        <translation>In der Simulation setzt der simulierte Bediener fort</translation>
    </message>
</context>
<context>
    <name>imualign::ui::LivePlot</name>
    <message>
        <source>Click: this unit alone / all units</source>
        <translation>Klick: nur dieser Prüfling / alle Prüflinge</translation>
    </message>
    <message>
        <source>no data yet</source>
        <translation>noch keine Daten</translation>
    </message>
    <message>
        <source>now</source>
        <translation>jetzt</translation>
    </message>
    <message>
        <source>−%1 s</source>
        <translation>−%1 s</translation>
    </message>
</context>
<context>
    <name>imualign::ui::LivePlotPanel</name>
    <message>
        <source>LIVE RATES  &lt;span style=&apos;font-weight:400; letter-spacing:0px&apos;&gt;°/s, last 30 s&lt;/span&gt;</source>
        <translation>LIVE-DREHRATEN  &lt;span style=&apos;font-weight:400; letter-spacing:0px&apos;&gt;°/s, letzte 30 s&lt;/span&gt;</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:%1&apos;&gt;━━&lt;/span&gt; gyro x &amp;nbsp; &lt;span style=&apos;color:%2&apos;&gt;━━&lt;/span&gt; gyro y &amp;nbsp; &lt;span style=&apos;color:%3&apos;&gt;━━&lt;/span&gt; gyro z &amp;nbsp; &lt;span style=&apos;color:%4; font-weight:900&apos;&gt;██&lt;/span&gt; table</source>
        <translation>&lt;span style=&apos;color:%1&apos;&gt;━━&lt;/span&gt; Kreisel x &amp;nbsp; &lt;span style=&apos;color:%2&apos;&gt;━━&lt;/span&gt; Kreisel y &amp;nbsp; &lt;span style=&apos;color:%3&apos;&gt;━━&lt;/span&gt; Kreisel z &amp;nbsp; &lt;span style=&apos;color:%4; font-weight:900&apos;&gt;██&lt;/span&gt; Drehtisch</translation>
    </message>
    <message>
        <source>Table —</source>
        <translation>Drehtisch —</translation>
    </message>
    <message>
        <source>Slot %1 · %2</source>
        <translation>Platz %1 · %2</translation>
    </message>
    <message>
        <source>Table %1 °/s</source>
        <translation>Drehtisch %1 °/s</translation>
    </message>
</context>
<context>
    <name>imualign::ui::MainWindow</name>
    <message>
        <source>imualign — IMU alignment station</source>
        <translation>imualign — IMU-Ausrichtungsprüfstand</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Bediener</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <source>Static noise</source>
        <translation>Statisches Rauschen</translation>
    </message>
    <message>
        <source>Calculators</source>
        <translation>Rechner</translation>
    </message>
    <message>
        <source>Engineering</source>
        <translation>Technik</translation>
    </message>
    <message>
        <source>Profile not taken</source>
        <translation>Profil nicht übernommen</translation>
    </message>
    <message>
        <source>The operator view keeps its profile: %1</source>
        <translation>Die Bedieneransicht behält ihr Profil: %1</translation>
    </message>
    <message>
        <source>Station not taken</source>
        <translation>Station nicht übernommen</translation>
    </message>
    <message>
        <source>The operator view keeps its station: %1</source>
        <translation>Die Bedieneransicht behält ihre Station: %1</translation>
    </message>
    <message>
        <source>%1 (engineer)  ·  Sign out</source>
        <translation>%1 (Ingenieur)  ·  Abmelden</translation>
    </message>
    <message>
        <source>Engineer sign-in</source>
        <translation>Ingenieur-Anmeldung</translation>
    </message>
    <message>
        <source>A run is in progress</source>
        <translation>Ein Lauf ist im Gange</translation>
    </message>
    <message>
        <source>Closing aborts the run: the table is stopped and the run is recorded as aborted.</source>
        <translation>Schließen bricht den Lauf ab: Der Drehtisch wird gestoppt und der Lauf als abgebrochen aufgezeichnet.</translation>
    </message>
    <message>
        <source>Keep running</source>
        <translation>Weiterlaufen lassen</translation>
    </message>
    <message>
        <source>Abort the run and close</source>
        <translation>Lauf abbrechen und schließen</translation>
    </message>
    <message>
        <source>Profile designer</source>
        <translation>Profilentwurf</translation>
    </message>
    <message>
        <source>Temperature models</source>
        <translation>Temperaturmodelle</translation>
    </message>
</context>
<context>
    <name>imualign::ui::NoisePage</name>
    <message>
        <source>%1 samples at %2 Hz (%3 s)</source>
        <translation>%1 Messwerte bei %2 Hz (%3 s)</translation>
    </message>
    <message>
        <source>Static capture noise</source>
        <translation>Statisches Rauschen</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Prüfling</translation>
    </message>
    <message>
        <source>Open recording…</source>
        <translation>Aufzeichnung öffnen…</translation>
    </message>
    <message>
        <source>Noise terms (IEEE 952 read-offs)</source>
        <translation>Rauschterme (IEEE 952)</translation>
    </message>
    <message>
        <source>ARW (deg/√h)</source>
        <translation>ARW (°/√h)</translation>
    </message>
    <message>
        <source>BI (deg/h)</source>
        <translation>BI (°/h)</translation>
    </message>
    <message>
        <source>BI at τ (s)</source>
        <translation>BI bei τ (s)</translation>
    </message>
    <message>
        <source>RRW (deg/h/√h)</source>
        <translation>RRW (°/h/√h)</translation>
    </message>
    <message>
        <source>angle random walk: the slope -1/2 line at tau = 1 s</source>
        <translation>Winkel-Random-Walk: die Gerade der Steigung −1/2 bei τ = 1 s</translation>
    </message>
    <message>
        <source>bias instability: the curve&apos;s minimum / 0.664</source>
        <translation>Bias-Instabilität: das Minimum der Kurve / 0,664</translation>
    </message>
    <message>
        <source>rate random walk: the slope +1/2 line at tau = 3 s</source>
        <translation>Drehraten-Random-Walk: die Gerade der Steigung +1/2 bei τ = 3 s</translation>
    </message>
    <message>
        <source>gyro x</source>
        <translation>Kreisel x</translation>
    </message>
    <message>
        <source>gyro y</source>
        <translation>Kreisel y</translation>
    </message>
    <message>
        <source>gyro z</source>
        <translation>Kreisel z</translation>
    </message>
    <message>
        <source>≤: the curve does not have the term&apos;s slope there; the read-off bounds the term.</source>
        <translation>≤: Die Kurve hat dort nicht die Steigung des Terms; die Ablesung ist eine Schranke für den Term.</translation>
    </message>
    <message>
        <source>Averaging decision</source>
        <translation>Mittelungszeit</translation>
    </message>
    <message>
        <source>rate (deg/s)</source>
        <translation>Rate (°/s)</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>basis</source>
        <translation>Grundlage</translation>
    </message>
    <message>
        <source>this run</source>
        <translation>dieser Lauf</translation>
    </message>
    <message>
        <source>run %1</source>
        <translation>Lauf %1</translation>
    </message>
    <message>
        <source>slot %1 · %2</source>
        <translation>Platz %1 · %2</translation>
    </message>
    <message>
        <source>Static capture of %1, slot %2 (%3): %4</source>
        <translation>Statische Erfassung von %1, Platz %2 (%3): %4</translation>
    </message>
    <message>
        <source>No static capture for %1 in %2</source>
        <translation>Keine statische Erfassung für %1 in %2</translation>
    </message>
    <message>
        <source>No static capture for %1: %2</source>
        <translation>Keine statische Erfassung für %1: %2</translation>
    </message>
    <message>
        <source>%1: cannot open: %2</source>
        <translation>%1: kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source> (read up to the damage: %1)</source>
        <translation> (bis zur Beschädigung gelesen: %1)</translation>
    </message>
    <message>
        <source> (run.json beside it unreadable: %1)</source>
        <translation> (run.json daneben unlesbar: %1)</translation>
    </message>
    <message>
        <source>static capture window of run %1</source>
        <translation>Fenster der statischen Erfassung von Lauf %1</translation>
    </message>
    <message>
        <source>whole recording</source>
        <translation>ganze Aufzeichnung</translation>
    </message>
    <message>
        <source>%1: the sample rate must be &gt; 0 Hz</source>
        <translation>%1: Die Abtastrate muss &gt; 0 Hz sein</translation>
    </message>
    <message>
        <source>text lines at %1 Hz</source>
        <translation>Textzeilen bei %1 Hz</translation>
    </message>
    <message>
        <source>%1: only %2 samples in the static capture (at least 64 needed)</source>
        <translation>%1: nur %2 Messwerte in der statischen Erfassung (mindestens 64 nötig)</translation>
    </message>
    <message>
        <source>%1, %2: %3%4</source>
        <translation>%1, %2: %3%4</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Open a raw recording</source>
        <translation>Rohaufzeichnung öffnen</translation>
    </message>
    <message>
        <source>Recordings (*.imr *.csv *.txt);;All files (*)</source>
        <translation>Aufzeichnungen (*.imr *.csv *.txt);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Sample rate</source>
        <translation>Abtastrate</translation>
    </message>
    <message>
        <source>Sample rate of the text lines (Hz):</source>
        <translation>Abtastrate der Textzeilen (Hz):</translation>
    </message>
    <message>
        <source>No static capture yet</source>
        <translation>Noch keine statische Erfassung</translation>
    </message>
    <message>
        <source>Run a calibration, or open a raw recording.</source>
        <translation>Führen Sie eine Kalibrierung durch oder öffnen Sie eine Rohaufzeichnung.</translation>
    </message>
    <message>
        <source>%1 s at %2 deg/s</source>
        <translation>%1 s bei %2 °/s</translation>
    </message>
    <message>
        <source>No averaging decision: it comes with a finished run (a recording opened from disk has none).</source>
        <translation>Keine Entscheidung zur Mittelung: Sie entsteht mit einem abgeschlossenen Lauf (eine von der Platte geöffnete Aufzeichnung hat keine).</translation>
    </message>
    <message>
        <source>This unit cannot meet the goal: %1</source>
        <translation>Dieser Prüfling kann das Ziel nicht erreichen: %1</translation>
    </message>
    <message>
        <source>Marked on the plot as dashed lines.</source>
        <translation>Im Diagramm als gestrichelte Linien markiert.</translation>
    </message>
</context>
<context>
    <name>imualign::ui::OperatorView</name>
    <message>
        <source>Simulate</source>
        <translation>Simulieren</translation>
    </message>
    <message>
        <source>Simulate: engineer only</source>
        <translation>Simulieren: nur Ingenieur</translation>
    </message>
    <message>
        <source>Run against imualign-sim (simulated table and IMUs) instead of the station&apos;s devices</source>
        <translation>Gegen imualign-sim (simulierter Drehtisch und simulierte IMUs) statt gegen die Geräte der Station laufen</translation>
    </message>
    <message>
        <source>This station file drives real devices: only a signed-in engineer may run it simulated</source>
        <translation>Diese Stationsdatei steuert echte Geräte: Nur ein angemeldeter Ingenieur darf sie simuliert laufen lassen</translation>
    </message>
    <message numerus="yes">
        <source>Station %1  ·  fixture %2 (%n slots)  ·  profile %3 %4</source>
        <translation>
            <numerusform>Station %1  ·  Vorrichtung %2 (%n Platz)  ·  Profil %3 %4</numerusform>
            <numerusform>Station %1  ·  Vorrichtung %2 (%n Plätze)  ·  Profil %3 %4</numerusform>
        </translation>
    </message>
    <message>
        <source>a run is in progress: the profile changes after it</source>
        <translation>ein Lauf ist im Gange: Das Profil wechselt danach</translation>
    </message>
    <message>
        <source>a run is in progress: the station changes after it</source>
        <translation>ein Lauf ist im Gange: Die Station wechselt danach</translation>
    </message>
    <message>
        <source>aborted by the operator</source>
        <translation>vom Bediener abgebrochen</translation>
    </message>
    <message>
        <source>STATION NOT READY</source>
        <translation>STATION NICHT BEREIT</translation>
    </message>
    <message>
        <source>IMU alignment test</source>
        <translation>IMU-Ausrichtungsprüfung</translation>
    </message>
    <message>
        <source>Units on the fixture</source>
        <translation>Prüflinge</translation>
    </message>
    <message>
        <source>START</source>
        <translation>START</translation>
    </message>
    <message>
        <source>Unload –
scan next batch</source>
        <translation>Entladen –
nächste Charge scannen</translation>
    </message>
    <message>
        <source>ABORT</source>
        <translation>STOPP</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>Schritte</translation>
    </message>
    <message>
        <source>%v of %m steps</source>
        <translation>%v von %m Schritten</translation>
    </message>
    <message>
        <source>Previous batch: no longer on the fixture</source>
        <translation>Vorige Charge: nicht mehr auf der Vorrichtung</translation>
    </message>
    <message>
        <source>Refused: fill the slots in order (slot %1 is empty)</source>
        <translation>Abgelehnt: Füllen Sie die Plätze der Reihe nach (Platz %1 ist leer)</translation>
    </message>
    <message>
        <source>Scan the serial number of each unit on the fixture first</source>
        <translation>Scannen Sie zuerst die Seriennummer jedes Prüflings auf der Vorrichtung</translation>
    </message>
    <message>
        <source>CANNOT START</source>
        <translation>START NICHT MÖGLICH</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Wird gestartet…</translation>
    </message>
    <message>
        <source>The station is not ready: call the engineer</source>
        <translation>Die Station ist nicht bereit: Rufen Sie den Ingenieur</translation>
    </message>
    <message>
        <source>Slot 1 first; a scan replaces the field&apos;s text.</source>
        <translation>Zuerst Platz 1; ein Scan ersetzt den Text im Feld.</translation>
    </message>
    <message>
        <source>Then press “Unload – scan next batch”, or scan the next batch&apos;s slot 1.</source>
        <translation>Drücken Sie dann „Entladen – nächste Charge scannen“ oder scannen Sie Platz 1 der nächsten Charge.</translation>
    </message>
    <message>
        <source>Simulation: the simulated operator remounts the fixture and continues.</source>
        <translation>Simulation: Der simulierte Bediener setzt die Vorrichtung um und fährt fort.</translation>
    </message>
    <message>
        <source>Remount the fixture, then press Continue  ·  waiting for operator %1</source>
        <translation>Vorrichtung umsetzen, dann Weiter drücken  ·  wartet auf den Bediener %1</translation>
    </message>
    <message>
        <source>ABORT stops the table at once.</source>
        <translation>STOPP hält den Drehtisch sofort an.</translation>
    </message>
    <message>
        <source>About %L1 s left</source>
        <translation>Noch etwa %L1 s</translation>
    </message>
    <message>
        <source>RUN STOPPED</source>
        <translation>LAUF GESTOPPT</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; Rate table: connected</source>
        <translation>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; Drehtisch: verbunden</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>Wird berechnet…</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#ffb020&apos;&gt;●&lt;/span&gt; Rate table: stopping</source>
        <translation>&lt;span style=&apos;color:#ffb020&apos;&gt;●&lt;/span&gt; Drehtisch: wird gestoppt</translation>
    </message>
    <message>
        <source>Waiting for the operator</source>
        <translation>Warten auf den Bediener</translation>
    </message>
    <message>
        <source>STATION FAULT</source>
        <translation>STATIONSSTÖRUNG</translation>
    </message>
    <message>
        <source>Finished %1</source>
        <translation>Fertig um %1</translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n units passed</source>
        <translation>
            <numerusform>%1 von %n Prüfling bestanden</numerusform>
            <numerusform>%1 von %n Prüflingen bestanden</numerusform>
        </translation>
    </message>
    <message>
        <source>finished %1</source>
        <translation>fertig um %1</translation>
    </message>
    <message>
        <source>run %1, recorded in %2</source>
        <translation>Lauf %1, gespeichert in %2</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>nicht gespeichert</translation>
    </message>
    <message>
        <source>Slot %1 · %2</source>
        <translation>Platz %1 · %2</translation>
    </message>
    <message>
        <source>Soaking: %1 left</source>
        <translation>Temperieren: noch %1</translation>
    </message>
</context>
<context>
    <name>imualign::ui::OutboxPoller</name>
    <message>
        <source>no station database yet</source>
        <translation>noch keine Stationsdatenbank</translation>
    </message>
</context>
<context>
    <name>imualign::ui::PlanForm</name>
    <message>
        <source>ADIS16485 model (data sheet: ARW 0.3 deg/√h, BI 6 deg/h)</source>
        <translation>ADIS16485-Modell (Datenblatt: ARW 0,3 °/√h, BI 6 °/h)</translation>
    </message>
    <message>
        <source>Poor gyro model (BI 150 deg/h: floor above Example 3&apos;s limit)</source>
        <translation>Modell eines schlechten Kreisels (BI 150 °/h: Boden über dem Grenzwert von Beispiel 3)</translation>
    </message>
    <message>
        <source>Averaging time</source>
        <translation>Mittelungszeit</translation>
    </message>
    <message>
        <source>Article Example 3: 100 deg/s on the table, a 0.1 deg alignment goal, noise 10 times below it; how long to average the ADIS16485&apos;s outputs.</source>
        <translation>Artikel Beispiel 3: 100 °/s auf dem Drehtisch, ein Ausrichtungsziel von 0,1°, Rauschen 10-mal darunter; wie lange die Ausgänge des ADIS16485 zu mitteln sind.</translation>
    </message>
    <message>
        <source>Load Example 3</source>
        <translation>Beispiel 3 laden</translation>
    </message>
    <message>
        <source>Goal</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <source>Table rate ω_TR</source>
        <translation>Tischrate ω_TR</translation>
    </message>
    <message>
        <source>deg/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <source>Alignment accuracy goal Ψ_T</source>
        <translation>Ziel der Ausrichtungsgenauigkeit Ψ_T</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Noise ratio k</source>
        <translation>Rauschverhältnis k</translation>
    </message>
    <message>
        <source>× below the goal</source>
        <translation>× unter dem Ziel</translation>
    </message>
    <message>
        <source>Gyro noise</source>
        <translation>Kreiselrauschen</translation>
    </message>
    <message>
        <source>White noise of an angle random walk</source>
        <translation>Weißes Rauschen eines Winkel-Random-Walks</translation>
    </message>
    <message>
        <source>An Allan deviation curve</source>
        <translation>Eine Allan-Abweichungskurve</translation>
    </message>
    <message>
        <source>Angle random walk N</source>
        <translation>Winkel-Random-Walk N</translation>
    </message>
    <message>
        <source>deg/√h</source>
        <translation>°/√h</translation>
    </message>
    <message>
        <source>A file (tau_s,dev rows in deg/s, e.g. imualign adev --csv)</source>
        <translation>Eine Datei (Zeilen tau_s,dev in °/s, z. B. von imualign adev --csv)</translation>
    </message>
    <message>
        <source>curve file</source>
        <translation>Kurvendatei</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>noise limit</source>
        <translation>Rauschgrenze</translation>
    </message>
    <message>
        <source>ω sin(Ψ_T) / k</source>
        <translation>ω sin(Ψ_T) / k</translation>
    </message>
    <message>
        <source>white noise density</source>
        <translation>Dichte des weißen Rauschens</translation>
    </message>
    <message>
        <source>N / 60</source>
        <translation>N / 60</translation>
    </message>
    <message>
        <source>Allan curve</source>
        <translation>Allan-Kurve</translation>
    </message>
    <message>
        <source>averaging time</source>
        <translation>Mittelungszeit</translation>
    </message>
    <message>
        <source>whole revolutions</source>
        <translation>ganze Umdrehungen</translation>
    </message>
    <message>
        <source>rounded up</source>
        <translation>aufgerundet</translation>
    </message>
    <message>
        <source>rate at which the floor meets it</source>
        <translation>Rate, bei der der Boden sie erreicht</translation>
    </message>
    <message>
        <source>k floor / sin(Ψ_T)</source>
        <translation>k · Boden / sin(Ψ_T)</translation>
    </message>
    <message>
        <source>Allan deviation curve</source>
        <translation>Allan-Abweichungskurve</translation>
    </message>
    <message>
        <source>Curves (*.csv *.txt);;All files (*)</source>
        <translation>Kurven (*.csv *.txt);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Curve file: required (choose a file or a built-in curve)</source>
        <translation>Kurvendatei: erforderlich (wählen Sie eine Datei oder eine eingebaute Kurve)</translation>
    </message>
    <message>
        <source>Curve file: cannot open &apos;%1&apos;</source>
        <translation>Kurvendatei: „%1“ kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Averaging time —</source>
        <translation>Mittelungszeit —</translation>
    </message>
    <message>
        <source>No result</source>
        <translation>Kein Ergebnis</translation>
    </message>
    <message>
        <source>&apos;%1&apos; must be &lt; 90</source>
        <translation>„%1“ muss &lt; 90 sein</translation>
    </message>
    <message>
        <source>No result: correct the field marked in red.</source>
        <translation>Kein Ergebnis: Korrigieren Sie das rot markierte Feld.</translation>
    </message>
    <message>
        <source>No result: %1</source>
        <translation>Kein Ergebnis: %1</translation>
    </message>
    <message>
        <source>%1 deg/s = %2 deg/h</source>
        <translation>%1 °/s = %2 °/h</translation>
    </message>
    <message>
        <source>%1 deg/s/√Hz</source>
        <translation>%1 °/s/√Hz</translation>
    </message>
    <message>
        <source>((N/60) / limit)²</source>
        <translation>((N/60) / Grenze)²</translation>
    </message>
    <message>
        <source>white noise</source>
        <translation>weißes Rauschen</translation>
    </message>
    <message>
        <source>N %1 deg/√h</source>
        <translation>N %1 °/√h</translation>
    </message>
    <message>
        <source>%1 points, floor %2 deg/s at %3 s</source>
        <translation>%1 Punkte, Boden %2 °/s bei %3 s</translation>
    </message>
    <message>
        <source>curve already below the limit</source>
        <translation>Kurve liegt schon unter der Grenze</translation>
    </message>
    <message>
        <source>log-log crossing</source>
        <translation>Schnittpunkt im Log-Log-Diagramm</translation>
    </message>
    <message>
        <source>model curve</source>
        <translation>Modellkurve</translation>
    </message>
    <message>
        <source>limit %1 deg/h</source>
        <translation>Grenze %1 °/h</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 s (%2 rev at %3 deg/s)</source>
        <translation>%1 s (%2 Umdr. bei %3 °/s)</translation>
    </message>
    <message>
        <source>Average %1 s</source>
        <translation>%1 s mitteln</translation>
    </message>
    <message>
        <source>Noise below %1 deg/h after averaging %2 s (%3 s in whole table revolutions).</source>
        <translation>Rauschen unter %1 °/h nach %2 s Mittelung (%3 s in ganzen Tischumdrehungen).</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>%1 deg/s</source>
        <translation>%1 °/s</translation>
    </message>
    <message>
        <source>No averaging time meets the limit</source>
        <translation>Keine Mittelungszeit hält die Grenze ein</translation>
    </message>
    <message>
        <source>no averaging time meets the limit: the curve&apos;s floor %1 deg/s is above %2 deg/s</source>
        <translation>keine Mittelungszeit hält die Grenze ein: Der Boden der Kurve %1 °/s liegt über %2 °/s</translation>
    </message>
</context>
<context>
    <name>imualign::ui::ProfilePage</name>
    <message>
        <source>Calibration profile</source>
        <translation>Kalibrierprofil</translation>
    </message>
    <message>
        <source>Built-in: %1</source>
        <translation>Eingebaut: %1</translation>
    </message>
    <message>
        <source>Open file…</source>
        <translation>Datei öffnen…</translation>
    </message>
    <message>
        <source>Plan: what the run does, in order</source>
        <translation>Plan: was der Lauf tut, der Reihe nach</translation>
    </message>
    <message>
        <source>#</source>
        <translation>Nr.</translation>
    </message>
    <message>
        <source>Phase</source>
        <translation>Phase</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>Achse</translation>
    </message>
    <message>
        <source>Rate °/s</source>
        <translation>Rate °/s</translation>
    </message>
    <message>
        <source>Accel °/s²</source>
        <translation>Beschl. °/s²</translation>
    </message>
    <message>
        <source>Settle</source>
        <translation>Einschwingen</translation>
    </message>
    <message>
        <source>Averaging</source>
        <translation>Mittelung</translation>
    </message>
    <message>
        <source>Settle criteria: ± tolerance, time within it, timeout from the rate command</source>
        <translation>Einschwingkriterien: ± Toleranz, Zeit darin, Zeitlimit ab dem Ratenbefehl</translation>
    </message>
    <message>
        <source>Capture and averaging</source>
        <translation>Erfassung und Mittelung</translation>
    </message>
    <message>
        <source>Limits a unit is judged against</source>
        <translation>Grenzwerte, nach denen ein Prüfling bewertet wird</translation>
    </message>
    <message>
        <source>Use for runs</source>
        <translation>Für Läufe verwenden</translation>
    </message>
    <message>
        <source>Open a calibration profile</source>
        <translation>Kalibrierprofil öffnen</translation>
    </message>
    <message>
        <source>Profiles (*.json);;All files (*)</source>
        <translation>Profile (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>File: %1</source>
        <translation>Datei: %1</translation>
    </message>
    <message>
        <source>the station file cannot be read: %1</source>
        <translation>die Stationsdatei kann nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>%1  ·  “%2” version %3  ·  SHA-256 %4…</source>
        <translation>%1  ·  „%2“ Version %3  ·  SHA-256 %4…</translation>
    </message>
    <message>
        <source>  ·  product %1, part number %2</source>
        <translation>  ·  Produkt %1, Teilenummer %2</translation>
    </message>
    <message>
        <source>“%1”</source>
        <translation>„%1“</translation>
    </message>
    <message>
        <source>✓  Valid for station %1</source>
        <translation>✓  Gültig für Station %1</translation>
    </message>
    <message>
        <source>Every rate is within the table&apos;s and the IMU&apos;s range, every acceleration within the table&apos;s, every axis can be mounted and every settle timeout covers its ramp.</source>
        <translation>Jede Rate liegt im Bereich des Drehtischs und der IMU, jede Beschleunigung in dem des Drehtischs, jede Achse kann montiert werden und jedes Einschwing-Zeitlimit deckt seine Rampe ab.</translation>
    </message>
    <message>
        <source>✗  The profile cannot be read</source>
        <translation>✗  Das Profil kann nicht gelesen werden</translation>
    </message>
    <message numerus="yes">
        <source>✗  Cannot run on station %1: %n problem(s)</source>
        <translation>
            <numerusform>✗  Kann nicht auf Station %1 laufen: %n Problem</numerusform>
            <numerusform>✗  Kann nicht auf Station %1 laufen: %n Probleme</numerusform>
        </translation>
    </message>
    <message>
        <source>static</source>
        <translation>statisch</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>at rest</source>
        <translation>in Ruhe</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>⟳  Operator prompt: mount the fixture with %1 up, along the table axis</source>
        <translation>⟳  Aufforderung an den Bediener: Vorrichtung mit %1 nach oben entlang der Tischachse montieren</translation>
    </message>
    <message>
        <source>±%1 °/s, %2 s, %3 s</source>
        <translation>±%1 °/s, %2 s, %3 s</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>automatisch</translation>
    </message>
    <message>
        <source>calibrate</source>
        <translation>kalibrieren</translation>
    </message>
    <message>
        <source>verify</source>
        <translation>verifizieren</translation>
    </message>
    <message>
        <source>Static capture</source>
        <translation>Statische Erfassung</translation>
    </message>
    <message>
        <source>Windows</source>
        <translation>Fenster</translation>
    </message>
    <message>
        <source>fixed, %1 s per window</source>
        <translation>fest, %1 s pro Fenster</translation>
    </message>
    <message>
        <source>auto, from the Allan deviation</source>
        <translation>automatisch, aus der Allan-Abweichung</translation>
    </message>
    <message>
        <source>Accuracy goal Ψ_T</source>
        <translation>Genauigkeitsziel Ψ_T</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Noise ratio k</source>
        <translation>Rauschverhältnis k</translation>
    </message>
    <message>
        <source>Window bounds</source>
        <translation>Fenstergrenzen</translation>
    </message>
    <message>
        <source>%1 s … %2 s</source>
        <translation>%1 s … %2 s</translation>
    </message>
    <message>
        <source>Whole revolutions</source>
        <translation>Ganze Umdrehungen</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <source>Motion default</source>
        <translation>Bewegung (Vorgabe)</translation>
    </message>
    <message>
        <source>%1 °/s², ±%2 °/s for %3 s</source>
        <translation>%1 °/s², ±%2 °/s für %3 s</translation>
    </message>
    <message>
        <source>Limits version</source>
        <translation>Grenzwertversion</translation>
    </message>
    <message>
        <source>Residual misalignment</source>
        <translation>Rest-Fehlausrichtung</translation>
    </message>
    <message>
        <source>≤ %1°</source>
        <translation>≤ %1°</translation>
    </message>
    <message>
        <source>Residual scale error</source>
        <translation>Rest-Skalenfaktorfehler</translation>
    </message>
    <message>
        <source>≤ %1 ppm</source>
        <translation>≤ %1 ppm</translation>
    </message>
    <message>
        <source>Angle uncertainty (1σ)</source>
        <translation>Winkelunsicherheit (1σ)</translation>
    </message>
    <message>
        <source>Dropped frames</source>
        <translation>Verlorene Datenrahmen</translation>
    </message>
    <message>
        <source>≤ %1 %</source>
        <translation>≤ %1 %</translation>
    </message>
    <message>
        <source>Raw misalignment</source>
        <translation>Rohe Fehlausrichtung</translation>
    </message>
    <message>
        <source>Raw scale error</source>
        <translation>Roher Skalenfaktorfehler</translation>
    </message>
    <message>
        <source>This profile is used for runs.</source>
        <translation>Dieses Profil wird für Läufe verwendet.</translation>
    </message>
    <message>
        <source>This profile is set for runs but cannot run on this station: the operator&apos;s START will refuse it.</source>
        <translation>Dieses Profil ist für Läufe eingestellt, kann aber auf dieser Station nicht laufen: Das START des Bedieners wird es ablehnen.</translation>
    </message>
    <message>
        <source>Fix the problems above to use this profile for runs (now: %1).</source>
        <translation>Beheben Sie die Probleme oben, um dieses Profil für Läufe zu verwenden (jetzt: %1).</translation>
    </message>
    <message>
        <source>Runs use %1.</source>
        <translation>Läufe verwenden %1.</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Abgelehnt: %1</translation>
    </message>
    <message>
        <source>Not changed: %1</source>
        <translation>Nicht geändert: %1</translation>
    </message>
</context>
<context>
    <name>imualign::ui::RequirementForm</name>
    <message>
        <source>Psi_%1</source>
        <translation>Psi_%1</translation>
    </message>
    <message>
        <source>phi_%1%2</source>
        <translation>phi_%1%2</translation>
    </message>
    <message>
        <source>no limit</source>
        <translation>keine Grenze</translation>
    </message>
    <message>
        <source>Allowable misalignment for a maneuver</source>
        <translation>Zulässige Fehlausrichtung für ein Manöver</translation>
    </message>
    <message>
        <source>Article eq. 5-13, Example 2: an antenna platform turns 30 deg in heading; the y and z gyros must keep their angle errors within 1 deg.</source>
        <translation>Artikel Gl. 5–13, Beispiel 2: Eine Antennenplattform dreht 30° im Kurs; die y- und z-Kreisel müssen ihre Winkelfehler innerhalb von 1° halten.</translation>
    </message>
    <message>
        <source>Load Example 2</source>
        <translation>Beispiel 2 laden</translation>
    </message>
    <message>
        <source>Maneuver</source>
        <translation>Manöver</translation>
    </message>
    <message>
        <source>Rotation about global %1, θ%1ω</source>
        <translation>Drehung um die globale %1, θ%1ω</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Allowed angle error</source>
        <translation>Zulässiger Winkelfehler</translation>
    </message>
    <message>
        <source>Gyros with a requirement:</source>
        <translation>Kreisel mit einer Anforderung:</translation>
    </message>
    <message>
        <source>gyro %1</source>
        <translation>Kreisel %1</translation>
    </message>
    <message>
        <source>Allowed error of gyro %1, e%1</source>
        <translation>Zulässiger Fehler des Kreisels %1, e%1</translation>
    </message>
    <message>
        <source>Check a unit</source>
        <translation>Einen Prüfling nachrechnen</translation>
    </message>
    <message>
        <source>Predict the angle error of these misalignment angles (eq. 16, 31)</source>
        <translation>Den Winkelfehler dieser Fehlausrichtungswinkel vorhersagen (Gl. 16, 31)</translation>
    </message>
    <message>
        <source>toward %1</source>
        <translation>zu %1</translation>
    </message>
    <message>
        <source>Diagonal: on-axis Ψ_i; off it: φ_ij, gyro i toward axis j.</source>
        <translation>Diagonale: auf der Achse Ψ_i; daneben: φ_ij, Kreisel i zur Achse j.</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Largest angle of each term alone, in deg: Ψ_i on-axis, φ_ij gyro i toward axis j; &quot;all at once&quot;: every term of the gyro together, worst-case signs.</source>
        <translation>Größter Winkel jedes Terms allein, in °: Ψ_i auf der Achse, φ_ij Kreisel i zur Achse j; „alle zugleich“: alle Terme des Kreisels zusammen, ungünstigste Vorzeichen.</translation>
    </message>
    <message>
        <source>max error</source>
        <translation>größter Fehler</translation>
    </message>
    <message>
        <source>about X</source>
        <translation>um X</translation>
    </message>
    <message>
        <source>about Y</source>
        <translation>um Y</translation>
    </message>
    <message>
        <source>about Z</source>
        <translation>um Z</translation>
    </message>
    <message>
        <source>all at once</source>
        <translation>alle zugleich</translation>
    </message>
    <message>
        <source>gyro X</source>
        <translation>Kreisel X</translation>
    </message>
    <message>
        <source>gyro Y</source>
        <translation>Kreisel Y</translation>
    </message>
    <message>
        <source>gyro Z</source>
        <translation>Kreisel Z</translation>
    </message>
    <message>
        <source>&quot;no limit&quot;: the maneuver cannot push that term&apos;s error past the allowed error (no rotation about that axis, or an allowed error larger than the rotation).</source>
        <translation>„keine Grenze“: Das Manöver kann den Fehler dieses Terms nicht über den zulässigen Fehler treiben (keine Drehung um diese Achse oder ein zulässiger Fehler größer als die Drehung).</translation>
    </message>
    <message>
        <source>PREDICTED ANGLE ERROR θG − θω (EQ. 31)</source>
        <translation>VORHERGESAGTER WINKELFEHLER θG − θω (GL. 31)</translation>
    </message>
    <message>
        <source>Requirement —</source>
        <translation>Anforderung —</translation>
    </message>
    <message>
        <source>Gyros with a requirement: choose at least one gyro</source>
        <translation>Kreisel mit einer Anforderung: Wählen Sie mindestens einen Kreisel</translation>
    </message>
    <message>
        <source>No result: correct the field marked in red.</source>
        <translation>Kein Ergebnis: Korrigieren Sie das rot markierte Feld.</translation>
    </message>
    <message>
        <source>No result: %1</source>
        <translation>Kein Ergebnis: %1</translation>
    </message>
    <message>
        <source>(no requirement)</source>
        <translation>(keine Anforderung)</translation>
    </message>
    <message>
        <source>Angle %1 (gyro %2 %3): %4</source>
        <translation>Winkel %1 (Kreisel %2 %3): %4</translation>
    </message>
    <message>
        <source>on-axis</source>
        <translation>auf der Achse</translation>
    </message>
    <message>
        <source>gyro %1 %2 deg  %3</source>
        <translation>Kreisel %1 %2°  %3</translation>
    </message>
    <message>
        <source>EXCEEDS the allowed %1 deg</source>
        <translation>ÜBERSCHREITET die zulässigen %1°</translation>
    </message>
    <message>
        <source>within the allowed %1 deg</source>
        <translation>innerhalb der zulässigen %1°</translation>
    </message>
    <message>
        <source>Misalignment ≤ %1 deg</source>
        <translation>Fehlausrichtung ≤ %1°</translation>
    </message>
    <message>
        <source>governing requirement: %1 deg (%2)</source>
        <translation>maßgebende Anforderung: %1° (%2)</translation>
    </message>
    <message>
        <source>The smallest single-term limit over the gyros with a requirement.</source>
        <translation>Die kleinste Grenze eines einzelnen Terms über die Kreisel mit einer Anforderung.</translation>
    </message>
    <message>
        <source>No limit</source>
        <translation>Keine Grenze</translation>
    </message>
    <message>
        <source>governing requirement: none</source>
        <translation>maßgebende Anforderung: keine</translation>
    </message>
    <message>
        <source>This maneuver cannot exceed the allowed errors.</source>
        <translation>Dieses Manöver kann die zulässigen Fehler nicht überschreiten.</translation>
    </message>
</context>
<context>
    <name>imualign::ui::ResultTile</name>
    <message>
        <source>Misalignment (deg)</source>
        <translation>Fehlausrichtung (°)</translation>
    </message>
    <message>
        <source>NO RESULT</source>
        <translation>OFFEN</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>i. O.</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>n. i. O.</translation>
    </message>
    <message>
        <source>→ Test again</source>
        <translation>→ Erneut prüfen</translation>
    </message>
    <message>
        <source>→ Reject bin</source>
        <translation>→ Ausschussbehälter</translation>
    </message>
    <message numerus="yes">
        <source>All %n reasons…</source>
        <translation>
            <numerusform>%n Grund…</numerusform>
            <numerusform>Alle %n Gründe…</numerusform>
        </translation>
    </message>
    <message>
        <source>From the previous batch: the serials changed</source>
        <translation>Aus der vorigen Charge: Die Seriennummern haben sich geändert</translation>
    </message>
    <message>
        <source>Slot %1 · %2</source>
        <translation>Platz %1 · %2</translation>
    </message>
    <message>
        <source>Why %1 (slot %2) did not pass:</source>
        <translation>Warum %1 (Platz %2) nicht bestanden hat:</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>Slot %1  ·  </source>
        <translation>Platz %1  ·  </translation>
    </message>
</context>
<context>
    <name>imualign::ui::RunDetailsPanel</name>
    <message>
        <source>No alignment was computed for this unit: the run stopped before its matrix existed.</source>
        <translation>Für diesen Prüfling wurde keine Ausrichtung berechnet: Der Lauf endete, bevor seine Matrix existierte.</translation>
    </message>
    <message>
        <source>M  (± standard uncertainty)</source>
        <translation>M  (± Standardunsicherheit)</translation>
    </message>
    <message>
        <source>M⁻¹  (applied by the host)</source>
        <translation>M⁻¹  (vom Host angewendet)</translation>
    </message>
    <message>
        <source>Misalignment (deg, gyro toward axis) and scale error</source>
        <translation>Fehlausrichtung (°, Kreisel zur Achse) und Skalenfaktorfehler</translation>
    </message>
    <message>
        <source>toward x</source>
        <translation>zu x</translation>
    </message>
    <message>
        <source>toward y</source>
        <translation>zu y</translation>
    </message>
    <message>
        <source>toward z</source>
        <translation>zu z</translation>
    </message>
    <message>
        <source>scale (ppm)</source>
        <translation>Skala (ppm)</translation>
    </message>
    <message>
        <source>gyro x</source>
        <translation>Kreisel x</translation>
    </message>
    <message>
        <source>gyro y</source>
        <translation>Kreisel y</translation>
    </message>
    <message>
        <source>gyro z</source>
        <translation>Kreisel z</translation>
    </message>
    <message>
        <source>Verification with M⁻¹ applied</source>
        <translation>Verifikation mit angewendeter M⁻¹</translation>
    </message>
    <message>
        <source>Rotation</source>
        <translation>Drehung</translation>
    </message>
    <message>
        <source>Rate
(deg/s)</source>
        <translation>Rate
(°/s)</translation>
    </message>
    <message>
        <source>Residual
(deg)</source>
        <translation>Rest
(°)</translation>
    </message>
    <message>
        <source>Limit
(deg)</source>
        <translation>Grenze
(°)</translation>
    </message>
    <message>
        <source>Scale
(ppm)</source>
        <translation>Skala
(ppm)</translation>
    </message>
    <message>
        <source>Limit
(ppm)</source>
        <translation>Grenze
(ppm)</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Prüfling</translation>
    </message>
    <message>
        <source>#</source>
        <translation>Nr.</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>Start (s)</source>
        <translation>Start (s)</translation>
    </message>
    <message>
        <source>Settle (s)</source>
        <translation>Einschwingen (s)</translation>
    </message>
    <message>
        <source>Averaging (s)</source>
        <translation>Mittelung (s)</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Messwerte</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>Schritte</translation>
    </message>
    <message>
        <source>Select a run to see its units, matrices and steps.</source>
        <translation>Wählen Sie einen Lauf, um seine Prüflinge, Matrizen und Schritte zu sehen.</translation>
    </message>
    <message>
        <source>Run %1</source>
        <translation>Lauf %1</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Gestartet</translation>
    </message>
    <message>
        <source> UTC</source>
        <translation> UTC</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>Station</translation>
    </message>
    <message>
        <source>Ended</source>
        <translation>Beendet</translation>
    </message>
    <message>
        <source>still running</source>
        <translation>läuft noch</translation>
    </message>
    <message>
        <source>Fixture</source>
        <translation>Vorrichtung</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Bediener</translation>
    </message>
    <message>
        <source>Profile</source>
        <translation>Profil</translation>
    </message>
    <message>
        <source>Uuid</source>
        <translation>UUID</translation>
    </message>
    <message>
        <source>Software</source>
        <translation>Software</translation>
    </message>
    <message>
        <source>SIMULATED STATION (seed %1): this run comes from the simulator; it is not a calibration of physical hardware.</source>
        <translation>SIMULIERTE STATION (Startwert %1): Dieser Lauf stammt aus dem Simulator; er ist keine Kalibrierung echter Hardware.</translation>
    </message>
    <message>
        <source>%1  ·  slot %2</source>
        <translation>%1  ·  Platz %2</translation>
    </message>
    <message>
        <source>Within every limit of the profile.</source>
        <translation>Innerhalb aller Grenzwerte des Profils.</translation>
    </message>
    <message>
        <source>The run is still running: this unit has no result yet.</source>
        <translation>Der Lauf läuft noch: Dieser Prüfling hat noch kein Ergebnis.</translation>
    </message>
    <message>
        <source>The run ended before this unit had a result.</source>
        <translation>Der Lauf endete, bevor dieser Prüfling ein Ergebnis hatte.</translation>
    </message>
    <message>
        <source>about %1</source>
        <translation>um %1</translation>
    </message>
    <message>
        <source>n/a</source>
        <translation>k. A.</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>i. O.</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>n. i. O.</translation>
    </message>
    <message>
        <source>No verification windows are stored for this unit.</source>
        <translation>Für diesen Prüfling sind keine Verifikationsfenster gespeichert.</translation>
    </message>
    <message>
        <source>Limits not available: %1.</source>
        <translation>Grenzwerte nicht verfügbar: %1.</translation>
    </message>
    <message>
        <source>Limits of profile %1 %2 (limits version %3).</source>
        <translation>Grenzwerte von Profil %1 %2 (Grenzwertversion %3).</translation>
    </message>
    <message>
        <source>Stored worst residual: %1 deg, %2 ppm.</source>
        <translation>Gespeicherter größter Rest: %1°, %2 ppm.</translation>
    </message>
    <message>
        <source>done</source>
        <translation>fertig</translation>
    </message>
    <message>
        <source>in progress</source>
        <translation>läuft</translation>
    </message>
</context>
<context>
    <name>imualign::ui::RunListModel</name>
    <message>
        <source>PASS</source>
        <translation>i. O.</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>n. i. O.</translation>
    </message>
    <message>
        <source>ERROR</source>
        <translation>FEHLER</translation>
    </message>
    <message>
        <source>PENDING</source>
        <translation>OFFEN</translation>
    </message>
    <message>
        <source>running</source>
        <translation>läuft</translation>
    </message>
    <message>
        <source>passed</source>
        <translation>bestanden</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>nicht bestanden</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1 pass</source>
        <translation>%1 i. O.</translation>
    </message>
    <message>
        <source>%1 fail</source>
        <translation>%1 n. i. O.</translation>
    </message>
    <message>
        <source>%1 error</source>
        <translation>%1 Fehler</translation>
    </message>
    <message>
        <source>%1 pending</source>
        <translation>%1 offen</translation>
    </message>
    <message>
        <source>%1 · sim</source>
        <translation>%1 · Sim.</translation>
    </message>
    <message>
        <source> UTC</source>
        <translation> UTC</translation>
    </message>
    <message>
        <source>Simulated station (seed %1): not a calibration of physical hardware</source>
        <translation>Simulierte Station (Startwert %1): keine Kalibrierung echter Hardware</translation>
    </message>
    <message>
        <source>The unit the serial filter names; the run: %1 pass, %2 fail, %3 error, %4 pending</source>
        <translation>Der Prüfling, den der Seriennummernfilter nennt; der Lauf: %1 i. O., %2 n. i. O., %3 Fehler, %4 offen</translation>
    </message>
    <message>
        <source>Started (UTC)</source>
        <translation>Gestartet (UTC)</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Lauf</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>Station</translation>
    </message>
    <message>
        <source>Fixture</source>
        <translation>Vorrichtung</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Bediener</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>Prüflinge</translation>
    </message>
    <message>
        <source>Verdicts</source>
        <translation>Urteile</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
</context>
<context>
    <name>imualign::ui::SerialFields</name>
    <message>
        <source>Slot %1</source>
        <translation>Platz %1</translation>
    </message>
    <message>
        <source>scan serial number</source>
        <translation>Seriennummer scannen</translation>
    </message>
</context>
<context>
    <name>imualign::ui::SignInDialog</name>
    <message>
        <source>Engineer sign-in</source>
        <translation>Ingenieur-Anmeldung</translation>
    </message>
    <message>
        <source>Sign in as an engineer</source>
        <translation>Als Ingenieur anmelden</translation>
    </message>
    <message>
        <source>Engineers may change the station&apos;s settings and the profile for runs. Every change is recorded with your name.</source>
        <translation>Ingenieure dürfen die Einstellungen der Station und das Profil für die Läufe ändern. Jede Änderung wird mit Ihrem Namen aufgezeichnet.</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>Benutzername</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Passwort</translation>
    </message>
    <message>
        <source>Sign in</source>
        <translation>Anmelden</translation>
    </message>
</context>
<context>
    <name>imualign::ui::SoakPanel</name>
    <message>
        <source>Set point %1 of %2: %3 °C  ·  chamber %4 °C  ·  stable %5 of %6</source>
        <translation>Sollwert %1 von %2: %3 °C  ·  Kammer %4 °C  ·  stabil %5 von %6</translation>
    </message>
    <message>
        <source>%1 left of %2 (the soak&apos;s timeout)</source>
        <translation>noch %1 von %2 (Zeitlimit des Temperierens)</translation>
    </message>
    <message>
        <source>the chamber air, %1 °C from the set point (band ± %2 °C)</source>
        <translation>die Kammerluft, %1 °C vom Sollwert entfernt (Band ± %2 °C)</translation>
    </message>
    <message>
        <source>Slot %1</source>
        <translation>Platz %1</translation>
    </message>
    <message>
        <source>%1 at %2 °C changes %3 °C/min (limit %4)</source>
        <translation>%1 bei %2 °C ändert sich um %3 °C/min (Grenze %4)</translation>
    </message>
    <message>
        <source>%1 at %2 °C: too few readings for a rate yet</source>
        <translation>%1 bei %2 °C: noch zu wenige Messwerte für eine Rate</translation>
    </message>
    <message>
        <source>Everything within the rule: holding for %1 of %2</source>
        <translation>Alles innerhalb der Regel: stabil seit %1 von %2</translation>
    </message>
    <message>
        <source>Holding the step: %1</source>
        <translation>Hält den Schritt auf: %1</translation>
    </message>
    <message>
        <source>%1 gave no temperature this time</source>
        <translation>%1 hat diesmal keine Temperatur geliefert</translation>
    </message>
    <message>
        <source>also %1</source>
        <translation>auch %1</translation>
    </message>
</context>
<context>
    <name>imualign::ui::SoakPlot</name>
    <message>
        <source>time in the soak (min:s)  ·  °C</source>
        <translation>Zeit im Temperieren (min:s)  ·  °C</translation>
    </message>
    <message>
        <source>chamber air</source>
        <translation>Kammerluft</translation>
    </message>
    <message>
        <source>set point ± %1 °C</source>
        <translation>Sollwert ± %1 °C</translation>
    </message>
    <message>
        <source>Slot %1</source>
        <translation>Platz %1</translation>
    </message>
</context>
<context>
    <name>imualign::ui::StationPage</name>
    <message>
        <source>Device settings</source>
        <translation>Geräteeinstellungen</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <source>Save as…</source>
        <translation>Speichern unter…</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Speichern</translation>
    </message>
    <message>
        <source>Rate table (Modbus)</source>
        <translation>Drehtisch (Modbus)</translation>
    </message>
    <message>
        <source>TCP (Ethernet)</source>
        <translation>TCP (Ethernet)</translation>
    </message>
    <message>
        <source>RTU (serial line)</source>
        <translation>RTU (serielle Leitung)</translation>
    </message>
    <message>
        <source>none (N)</source>
        <translation>keine (N)</translation>
    </message>
    <message>
        <source>even (E)</source>
        <translation>gerade (E)</translation>
    </message>
    <message>
        <source>odd (O)</source>
        <translation>ungerade (O)</translation>
    </message>
    <message>
        <source>A register map file (relative to the station file&apos;s folder), or “builtin” for the simulator&apos;s map</source>
        <translation>Eine Registerzuordnungsdatei (relativ zum Ordner der Stationsdatei) oder „builtin“ für die Zuordnung des Simulators</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Choose a register map file</source>
        <translation>Registerzuordnungsdatei wählen</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <source>Host</source>
        <translation>Host</translation>
    </message>
    <message>
        <source>TCP port</source>
        <translation>TCP-Port</translation>
    </message>
    <message>
        <source>Unit id</source>
        <translation>Unit-ID</translation>
    </message>
    <message>
        <source>Serial port</source>
        <translation>Serielle Schnittstelle</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>Baudrate</translation>
    </message>
    <message>
        <source>Parity</source>
        <translation>Parität</translation>
    </message>
    <message>
        <source>Slave id</source>
        <translation>Slave-ID</translation>
    </message>
    <message>
        <source>Response timeout (ms)</source>
        <translation>Antwort-Zeitlimit (ms)</translation>
    </message>
    <message>
        <source>Byte timeout (ms)</source>
        <translation>Byte-Zeitlimit (ms)</translation>
    </message>
    <message>
        <source>Register map</source>
        <translation>Registerzuordnung</translation>
    </message>
    <message>
        <source>Fixture: IMU serial ports</source>
        <translation>Vorrichtung: serielle Schnittstellen der IMUs</translation>
    </message>
    <message>
        <source>Pick a port or type its path (a pseudo-terminal such as /dev/pts/7 is not listed).</source>
        <translation>Wählen Sie eine Schnittstelle oder geben Sie ihren Pfad ein (ein Pseudoterminal wie /dev/pts/7 ist nicht aufgeführt).</translation>
    </message>
    <message>
        <source>Changes to save</source>
        <translation>Zu speichernde Änderungen</translation>
    </message>
    <message>
        <source>Register maps (*.json);;All files (*)</source>
        <translation>Registerzuordnungen (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Save the station file as</source>
        <translation>Stationsdatei speichern unter</translation>
    </message>
    <message>
        <source>Station files (*.json)</source>
        <translation>Stationsdateien (*.json)</translation>
    </message>
    <message>
        <source>station %1: cannot read: %2</source>
        <translation>Station %1: nicht lesbar: %2</translation>
    </message>
    <message>
        <source>station %1: not a JSON object: %2</source>
        <translation>Station %1: kein JSON-Objekt: %2</translation>
    </message>
    <message>
        <source>The built-in station: %1</source>
        <translation>Die eingebaute Station: %1</translation>
    </message>
    <message>
        <source>Station file %1</source>
        <translation>Stationsdatei %1</translation>
    </message>
    <message>
        <source>The built-in station is read-only: “Save as…” writes your settings to a station file, which the station then uses (and remembers).</source>
        <translation>Die eingebaute Station ist schreibgeschützt: „Speichern unter…“ schreibt Ihre Einstellungen in eine Stationsdatei, die die Station dann verwendet (und sich merkt).</translation>
    </message>
    <message>
        <source>Slot</source>
        <translation>Platz</translation>
    </message>
    <message>
        <source>Decoder</source>
        <translation>Decoder</translation>
    </message>
    <message>
        <source>Slot %1</source>
        <translation>Platz %1</translation>
    </message>
    <message>
        <source>binary frame</source>
        <translation>Binärrahmen</translation>
    </message>
    <message>
        <source>text lines</source>
        <translation>Textzeilen</translation>
    </message>
    <message>
        <source>✓  The station loader accepts these settings (the same check as imualign run --station).</source>
        <translation>✓  Der Stationslader akzeptiert diese Einstellungen (dieselbe Prüfung wie imualign run --station).</translation>
    </message>
    <message>
        <source>✗  %1</source>
        <translation>✗  %1</translation>
    </message>
    <message>
        <source>No changes.</source>
        <translation>Keine Änderungen.</translation>
    </message>
    <message>
        <source>Not saved: the built-in station is read-only; use “Save as…”.</source>
        <translation>Nicht gespeichert: Die eingebaute Station ist schreibgeschützt; verwenden Sie „Speichern unter…“.</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Nothing to save.</source>
        <translation>Nichts zu speichern.</translation>
    </message>
</context>
<context>
    <name>imualign::ui::StepList</name>
    <message>
        <source>Static capture (%L1 s)</source>
        <translation>Statische Erfassung (%L1 s)</translation>
    </message>
    <message>
        <source>Compute M and M⁻¹, verify, judge</source>
        <translation>M und M⁻¹ berechnen, verifizieren, bewerten</translation>
    </message>
    <message>
        <source>Stop the table, store the results</source>
        <translation>Drehtisch stoppen, Ergebnisse speichern</translation>
    </message>
</context>
<context>
    <name>imualign::ui::ThermalModelPlot</name>
    <message>
        <source>temperature (°C)</source>
        <translation>Temperatur (°C)</translation>
    </message>
    <message>
        <source>line: model; filled: fitted; open: held out; bars: U (k = 2)</source>
        <translation>Linie: Modell; gefüllt: angepasst; offen: zurückgehalten; Balken: U (k = 2)</translation>
    </message>
</context>
<context>
    <name>imualign::ui::ThermalPage</name>
    <message>
        <source>Calibration over temperature</source>
        <translation>Kalibrierung über der Temperatur</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Prüfling</translation>
    </message>
    <message>
        <source>Bias against temperature (deg/s)</source>
        <translation>Bias über der Temperatur (°/s)</translation>
    </message>
    <message>
        <source>Scale error against temperature (ppm)</source>
        <translation>Skalenfaktorfehler über der Temperatur (ppm)</translation>
    </message>
    <message>
        <source>Misalignment against temperature (deg)</source>
        <translation>Fehlausrichtung über der Temperatur (°)</translation>
    </message>
    <message>
        <source>slot %1 · %2</source>
        <translation>Platz %1 · %2</translation>
    </message>
    <message>
        <source>No thermal run yet: the models of a run with a chamber show here when it ends.</source>
        <translation>Noch kein Temperaturlauf: Die Modelle eines Laufs mit Klimakammer erscheinen hier, wenn er endet.</translation>
    </message>
    <message>
        <source>No thermal run yet</source>
        <translation>Noch kein Temperaturlauf</translation>
    </message>
    <message>
        <source>bias %1</source>
        <translation>Bias %1</translation>
    </message>
    <message>
        <source>gyro %1</source>
        <translation>Kreisel %1</translation>
    </message>
    <message>
        <source>No estimate at any set point</source>
        <translation>An keinem Sollwert eine Schätzung</translation>
    </message>
    <message>
        <source>Model: order %1, fitted over %2 to %3 °C</source>
        <translation>Modell: Ordnung %1, angepasst über %2 bis %3 °C</translation>
    </message>
    <message>
        <source>No model: %1</source>
        <translation>Kein Modell: %1</translation>
    </message>
    <message>
        <source>held out at %1 °C: largest |estimate − model| / u %2</source>
        <translation>zurückgehalten bei %1 °C: größtes |Schätzung − Modell| / u %2</translation>
    </message>
    <message>
        <source>residual misalignment after compensation %1 deg</source>
        <translation>Rest-Fehlausrichtung nach der Kompensation %1°</translation>
    </message>
    <message numerus="yes">
        <source>sensor disagrees with the chamber at %n set point(s)</source>
        <translation>
            <numerusform>Sensor weicht an %n Sollwert von der Kammer ab</numerusform>
            <numerusform>Sensor weicht an %n Sollwerten von der Kammer ab</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>The IMU alignment station&apos;s window: the operator view, and the engineering view after an engineer signs in.</source>
        <translation>Das Fenster des IMU-Ausrichtungsprüfstands: die Bedieneransicht und nach der Anmeldung eines Ingenieurs die Technik-Ansicht.</translation>
    </message>
    <message>
        <source>Station configuration (default: the file an engineer last saved, else the built-in simulated station).</source>
        <translation>Stationskonfiguration (Vorgabe: die zuletzt von einem Ingenieur gespeicherte Datei, sonst die eingebaute simulierte Station).</translation>
    </message>
    <message>
        <source>Profile file, or a built-in profile: default, short (default: the one an engineer last chose, else default).</source>
        <translation>Profildatei oder ein eingebautes Profil: default, short (Vorgabe: das zuletzt von einem Ingenieur gewählte, sonst default).</translation>
    </message>
    <message>
        <source>Results database (default: the station&apos;s, else the user&apos;s data directory).</source>
        <translation>Ergebnisdatenbank (Vorgabe: die der Station, sonst im Datenverzeichnis des Benutzers).</translation>
    </message>
    <message>
        <source>Parent directory of the raw recordings.</source>
        <translation>Übergeordnetes Verzeichnis der Rohaufzeichnungen.</translation>
    </message>
    <message>
        <source>Operator name for the record (default: $USER).</source>
        <translation>Name des Bedieners für die Aufzeichnung (Vorgabe: $USER).</translation>
    </message>
    <message>
        <source>Simulation seed.</source>
        <translation>Startwert der Simulation.</translation>
    </message>
    <message>
        <source>Pass an option to imualign-sim (repeatable).</source>
        <translation>Eine Option an imualign-sim weitergeben (wiederholbar).</translation>
    </message>
    <message>
        <source>Language of the texts, numbers and times: de, zh_CN, en (default: the system&apos;s; English when no translation is installed).</source>
        <translation>Sprache der Texte, Zahlen und Uhrzeiten: de, zh_CN, en (Vorgabe: die des Systems; Englisch, wenn keine Übersetzung installiert ist).</translation>
    </message>
</context>
</TS>
