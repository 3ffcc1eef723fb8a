/*
 * The report page around its data (see html_report.h): one HTML file with everything inline,
 * so that it opens offline in any browser. The map is Leaflet (BSD-2-clause, Debian's
 * libjs-leaflet, read into the program at build time by cmake/EmbedAssets.cmake, its licence
 * notice in the page); a build that did not find it gives a page whose view is the script's
 * own SVG plot, and the page says so. The script and style sheet are cli/out/report/report.js and
 * report.css, embedded the same way.
 */
#include "html_report.h"
#include <string.h>

extern const unsigned char html_asset_leaflet_js[], html_asset_leaflet_css[], html_asset_report_js[],
    html_asset_report_css[];
extern const size_t html_asset_leaflet_js_len, html_asset_leaflet_css_len, html_asset_report_js_len,
    html_asset_report_css_len;
extern const int html_asset_have_leaflet;

void html_write_inline(FILE *f, const char *s, size_t n)
{
    /* "</" could end the element, "<!--" could start the script's escaped state, in which a
     * later "<script" hides the end tag; in JavaScript strings and CSS "\/" and "\!" are the
     * characters themselves, and neither can appear outside a string in either language. */
    for (size_t i = 0; i < n; i++) {
        if (s[i] == '<' && i + 1 < n && (s[i + 1] == '/' || s[i + 1] == '!')) fputs("<\\", f);
        else fputc(s[i], f);
    }
}

static const char leaflet_notice[] =
    "Leaflet 1.x, https://leafletjs.com\n"
    "Copyright (c) 2010-2019, Vladimir Agafonkin\n"
    "Copyright (c) 2010-2011, CloudMade\n"
    "All rights reserved.\n"
    "\n"
    "Redistribution and use in source and binary forms, with or without modification, are\n"
    "permitted provided that the following conditions are met:\n"
    "\n"
    "   1. Redistributions of source code must retain the above copyright notice, this list of\n"
    "      conditions and the following disclaimer.\n"
    "\n"
    "   2. Redistributions in binary form must reproduce the above copyright notice, this list\n"
    "      of conditions and the following disclaimer in the documentation and/or other materials\n"
    "      provided with the distribution.\n"
    "\n"
    "THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS \"AS IS\" AND ANY EXPRESS\n"
    "OR IMPLIED WARRANTIES, INCLUDING, BUT NOT LIMITED TO, THE IMPLIED WARRANTIES OF\n"
    "MERCHANTABILITY AND FITNESS FOR A PARTICULAR PURPOSE ARE DISCLAIMED. IN NO EVENT SHALL THE\n"
    "COPYRIGHT HOLDERS OR CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT, INCIDENTAL, SPECIAL,\n"
    "EXEMPLARY, OR CONSEQUENTIAL DAMAGES (INCLUDING, BUT NOT LIMITED TO, PROCUREMENT OF SUBSTITUTE\n"
    "GOODS OR SERVICES; LOSS OF USE, DATA, OR PROFITS; OR BUSINESS INTERRUPTION) HOWEVER CAUSED AND\n"
    "ON ANY THEORY OF LIABILITY, WHETHER IN CONTRACT, STRICT LIABILITY, OR TORT (INCLUDING\n"
    "NEGLIGENCE OR OTHERWISE) ARISING IN ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED\n"
    "OF THE POSSIBILITY OF SUCH DAMAGE.\n";

static void inline_asset(FILE *f, const char *open, const unsigned char *a, size_t n, const char *close)
{
    fputs(open, f);
    html_write_inline(f, (const char *)a, n);
    fputs(close, f);
}

void html_write_page(FILE *f, const html_src *s)
{
    fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
          "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
          "<meta name=\"generator\" content=\"chute report\">\n"
          "<title>chute report</title>\n",
          f);
    if (html_asset_have_leaflet) {
        /* The notice as a comment, and shown in the page's "About" box (report.js). */
        fputs("<!--\n", f);
        fputs(leaflet_notice, f);
        fputs("-->\n", f);
        inline_asset(f, "<style>\n", html_asset_leaflet_css, html_asset_leaflet_css_len, "\n</style>\n");
    }
    inline_asset(f, "<style>\n", html_asset_report_css, html_asset_report_css_len, "\n</style>\n");
    fputs("</head>\n<body>\n<div id=\"app\"><noscript>This report needs JavaScript to draw its map; the run's "
          "numbers are in summary.json (or carp.json) beside it.</noscript></div>\n",
          f);
    html_write_data(f, s);
    /* The notice again as a JSON string, for the page's About box (null: no Leaflet inside). */
    fputs("<script type=\"application/json\" id=\"chute-leaflet-notice\">", f);
    if (html_asset_have_leaflet) {
        fputc('"', f);
        for (const char *p = leaflet_notice; *p; p++) {
            if (*p == '\n') fputs("\\n", f);
            else if (*p == '"') fputs("\\\"", f);
            else fputc(*p, f);
        }
        fputc('"', f);
    } else {
        fputs("null", f);
    }
    fputs("</script>\n", f);
    if (html_asset_have_leaflet)
        inline_asset(f, "<script>\n", html_asset_leaflet_js, html_asset_leaflet_js_len, "\n</script>\n");
    inline_asset(f, "<script>\n", html_asset_report_js, html_asset_report_js_len, "\n</script>\n");
    fputs("</body>\n</html>\n", f);
}
