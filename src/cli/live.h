/* live.h - kick live's entry point (issue 36, docs/live.md): a lesson's
 * text in, one run's results out, for the lesson page's live panel. The
 * WebAssembly module kick-live.js exports these; the page's script
 * (web/live_api.js, window.kick) calls them. Natively they are what
 * `kick run LESSON --run NAME --no-pictures` does, without the command line:
 * the same parser, messages, simulation and files.
 */
#ifndef KICK_CLI_LIVE_H
#define KICK_CLI_LIVE_H

/* Reads TEXT, a lesson named NAME (a file name such as
 * "04-actuated-gait.lesson": the messages say it, summary.txt's `lesson`
 * key gives it, its stem must be a lesson's), as `kick run NAME --no-pictures`
 * reads the file, and when RUN is not NULL simulates the run called RUN and
 * writes its steps.csv, trajectory.csv and summary.txt into DIR (made if
 * missing; the same bytes as kick run writes). Returns
 *    0   done (RUN NULL: the lesson is good);
 *   >0   the lesson has that many errors: kick_live_messages() holds them as
 *        `kick check` prints them, one a line, `NAME:LINE: message` (or
 *        `NAME: message` for the whole file);
 *   -1   no run called RUN, or the run could not be simulated or written:
 *        kick_live_messages() says why, as one line. */
int kick_live_run(const char *name, const char *text, const char *run, const char *dir);

/* TEXT edited as the overrides in EDITS (`[RUN.]SECTION.KEY=VALUE`, one a
 * line: a suggested edit's) say, by kick_lesson_edit_text: the new text,
 * kept until the next call; NULL when an edit cannot be made, and then
 * kick_live_messages() says why. */
const char *kick_live_edit(const char *text, const char *edits);

/* The messages of the last kick_live_run or kick_live_edit ("" after a
 * good one). */
const char *kick_live_messages(void);

#endif
