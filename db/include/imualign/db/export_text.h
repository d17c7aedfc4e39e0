#pragma once
// Text inside the exports, escaped so every export is a well-formed document
// whatever an id holds (docs/records.md, "Exports"). Each function makes one
// kind of cell or token; the exports (exports.cpp, the certificate's
// canonical text) build their documents only from these.

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace imualign::db {

// A CSV text cell (RFC 4180): quoted when it holds a comma, a quote, CR or
// LF or begins or ends with a space, quotes doubled. A cell beginning with
// = + - @ TAB or CR, which a spreadsheet would run as a formula, gets a
// leading apostrophe (inside the quotes) so it reads as text.
QString csvTextCell(const QString &text);
// One CSV record from cells already made (csvTextCell, or numbers), LF-ended.
QString csvRecord(const QStringList &cells);

// A C string literal with its quotes: printable ASCII as is (except " \ and
// ?, escaped), every other byte of the UTF-8 text as a three-digit octal
// escape, so the literal holds exactly the text's bytes and nothing in it can
// end the string, start a comment or a directive, or form a trigraph.
QString cStringLiteral(const QString &text);
// Text for a C comment, from a safe subset only: letters and digits of
// ASCII, space and . _ : + - = , ( ); any other character becomes '_'. No "*/",
// "/*", "//", backslash or newline can appear. The raw text goes in a
// cStringLiteral beside it.
QString cCommentText(const QString &text);
// Upper-case ASCII letters and digits of `text`, every other character '_':
// a part of a C identifier.
QString cIdentifierPart(const QString &text);

// A value of the certificate's canonical text: the JSON string literal of
// `text` (quotes, backslash and every control character escaped), so a value
// can never contain a line break or look like another key=value field.
QString canonicalValue(const QString &text);

}  // namespace imualign::db
