"""A Deadline 10 command-line plugin for glint: each task renders its frame range in one glint
process (--frames START-END), whose ALF_PROGRESS lines Deadline reads as the task's progress
(0 to 100 % once over the range) and whose exit code decides success (README "Exit codes").

Install: copy this folder to <repository>/custom/plugins/glint. Submit with a job info file
(Plugin=glint, Frames=1-100, ChunkSize=10) and a plugin info file with SceneFile=, OutputFile=
(#### is the frame number) and optionally Threads= and Arguments= (more glint options).
"""
import shlex


def glint_arguments(scene, output, start, end, threads=0, extra=""):
    """The glint command line (without the executable) for frames start..end of a chunk."""
    args = ["render", scene, "--frames", f"{start}-{end}", "-o", output,
            "--progress", "alf", "--skip-existing", "--resume"]
    if threads > 0:
        args += ["--threads", str(threads)]
    return args + shlex.split(extra)


try:
    from Deadline.Plugins import DeadlinePlugin
    from Deadline.Scripting import RepositoryUtils
except ImportError:  # imported outside Deadline, as tests/deadline_plugin_test.py does
    DeadlinePlugin = None


def GetDeadlinePlugin():
    return GlintPlugin()


def CleanupDeadlinePlugin(plugin):
    plugin.Cleanup()


if DeadlinePlugin is not None:

    class GlintPlugin(DeadlinePlugin):
        def __init__(self):
            super().__init__()
            self.InitializeProcessCallback += self.InitializeProcess
            self.RenderExecutableCallback += self.RenderExecutable
            self.RenderArgumentCallback += self.RenderArgument

        def Cleanup(self):
            for handler in self.StdoutHandlers:
                del handler.HandleCallback
            del self.InitializeProcessCallback
            del self.RenderExecutableCallback
            del self.RenderArgumentCallback

        def InitializeProcess(self):
            self.SingleFramesOnly = False
            self.StdoutHandling = True
            # glint prints progress on stdout ("ALF_PROGRESS n%") and its errors on stderr as
            # "file:line:col: error: ..." or "error: ..."; the exit code is what fails a task.
            self.AddStdoutHandlerCallback(r".*ALF_PROGRESS ([0-9]+)%.*").HandleCallback += \
                self.HandleProgress
            self.AddStdoutHandlerCallback(r".*glint: warning: (.*)").HandleCallback += \
                self.HandleWarning

        def HandleProgress(self):
            self.SetProgress(float(self.GetRegexMatch(1)))
            self.SetStatusMessage("rendering: " + self.GetRegexMatch(1) + " %")

        def HandleWarning(self):
            self.LogWarning(self.GetRegexMatch(1))

        def RenderExecutable(self):
            return self.GetRenderExecutable("Glint_Executable", "glint")

        def RenderArgument(self):
            scene = RepositoryUtils.CheckPathMapping(self.GetPluginInfoEntry("SceneFile"))
            output = RepositoryUtils.CheckPathMapping(self.GetPluginInfoEntry("OutputFile"))
            threads = self.GetIntegerPluginInfoEntryWithDefault("Threads", 0)
            extra = self.GetPluginInfoEntryWithDefault("Arguments", "")
            args = glint_arguments(scene, output, self.GetStartFrame(), self.GetEndFrame(),
                                   threads, extra)
            return " ".join(shlex.quote(a) for a in args)
