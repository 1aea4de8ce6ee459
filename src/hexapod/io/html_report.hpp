// A report's Markdown as one self-contained HTML5 page (report.md beside report.html): no file
// outside the page is needed to read it, the figures are embedded as base64 data: URLs.
//
// The Markdown is the subset our reports are written in: ATX headings (# to ######), paragraphs
// (consecutive lines), `-` bullet lists, GitHub pipe tables (a header row, a --- delimiter row with
// optional : alignment, body rows; \| is a literal pipe), ``` fenced code blocks, HTML comments on
// lines of their own (dropped), and inline `code`, **bold**, *italic*, [text](url) links,
// \-escapes and ![alt](file.png|svg) images. Every other character is text: &, <, > and " are
// always escaped, so nothing in the Markdown is ever taken as HTML; Unicode passes through as
// UTF-8. A paragraph of images alone becomes one <figure> per image, its alt text the
// <figcaption>. In table cells the words PASS, FAIL and NOT EVALUATED are marked (class "pass",
// "fail", "not-evaluated"), numeric cells are right-aligned, a cell holding one value with its unit
// ("<= 50.00 um") is class "value" and never wraps, and every space between a number and its unit
// (or a comparison and its number) is a no-break space, so that no value breaks across lines.
// Links only keep an href that is relative, a #fragment, or http:, https: or mailto: (others are
// written as their text), and the
// page's Content Security Policy forbids scripts and every external resource.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace hexapod::io {

// RFC 4648 base64 (standard alphabet, '=' padding, no line breaks).
std::string base64_encode(std::string_view bytes);

// `text` with &, <, > and " replaced by their character references: safe as element content and
// inside a double-quoted attribute value.
std::string html_escape(std::string_view text);

// The complete HTML document for `markdown`, titled `title`. Images are read from
// image_dir / <the path in the Markdown> (.png, .svg, .jpg/.jpeg, .gif). Throws InputError naming
// the image when a file is missing, unreadable or empty, or its type is not one of those.
std::string markdown_to_html(const std::string& markdown, const std::string& title,
                             const std::filesystem::path& image_dir);

}  // namespace hexapod::io
