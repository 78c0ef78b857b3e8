// SPDX-License-Identifier: Apache-2.0
#pragma once
// The output folder of one command, replaced as a whole. Everything is written into a temporary
// sibling folder, PARENT/.NAME.tmpPID, and commit() puts it in the folder's place with one
// rename (an atomic exchange, renameat2 RENAME_EXCHANGE, when the folder exists), so a reader sees
// the previous complete set or the new complete set, never a mixture. Without commit() (a failed
// run, an exception) the temporary folder is removed; a kill -9 leaves at most that folder, which
// the next OutputSet of the same folder removes.
//
// Because the folder is replaced, it may hold only what the command writes (its own names), so
// that no file of the user's is lost: anything else in it is an OutputError.
#include <filesystem>
#include <string>
#include <vector>

namespace hydrosim {

struct OutputNames {
    std::vector<std::string> files; // regular files, e.g. "summary.json"
    std::vector<std::string> folders; // subfolders, e.g. "PI"
    std::vector<std::string> folderFiles; // the files a subfolder may hold
};

class OutputSet {
public:
    // Checks dir (creatable, a directory or a link to one, writable, holding only `own` names) and
    // creates the staging folder, before anything is simulated. Throws OutputError naming the path
    // and why.
    OutputSet(const std::filesystem::path& dir, OutputNames own);
    ~OutputSet();
    OutputSet(const OutputSet&) = delete;
    OutputSet& operator=(const OutputSet&) = delete;

    // Where the outputs are written until commit().
    const std::filesystem::path& staging() const { return staging_; }
    // The folder as given, for messages.
    const std::filesystem::path& dir() const { return dir_; }
    // Puts the staging folder in dir's place (the previous set is removed). Throws OutputError.
    void commit();

private:
    std::filesystem::path dir_, final_, staging_;
    bool committed_ = false;
};

// For a process about to end without unwinding (the wall-time watchdog, an allocation that
// failed): removes the staging folder of every OutputSet not yet committed and keeps their lock,
// so that none commits or starts after it; says how many it removed and how many sets this
// process had put in place, so that the last message can say which. Call it only right before
// std::_Exit.
struct AbandonedOutputs {
    int removed = 0; // staging folders removed: their outputs are not written
    int committed = 0; // sets put in place before: complete, and they stay
};
AbandonedOutputs abandonOutputSets();
// "no outputs written", or what is in place: the end of such a last message.
std::string abandonedOutputsInWords(const AbandonedOutputs& a);

} // namespace hydrosim
