<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Defence.Back.coordinator" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="task.Back.DefenderTask">
 <graphics><position x="460.0" y="60.0"/></graphics>
 <name><value>task.Back.DefenderTask</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.begin">
 <graphics><position x="460.0" y="140.0"/></graphics>
 <name><value>Back.DefenderTask.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.when.DefHasBall.held">
 <graphics><position x="460.0" y="220.0"/></graphics>
 <name><value>Back.DefenderTask.when.DefHasBall.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefHasBall">
 <graphics><position x="60.0" y="60.0"/></graphics>
 <name><value>predicate.Back.DefHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Back.PlayTheBall">
 <graphics><position x="540.0" y="60.0"/></graphics>
 <name><value>task.Back.PlayTheBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.begin">
 <graphics><position x="460.0" y="300.0"/></graphics>
 <name><value>Back.PlayTheBall.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.end">
 <graphics><position x="460.0" y="380.0"/></graphics>
 <name><value>Back.PlayTheBall.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.PassOrClear.PassBack.taken">
 <graphics><position x="460.0" y="460.0"/></graphics>
 <name><value>Back.PlayTheBall.PassOrClear.PassBack.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.PassBackToKeeper">
 <graphics><position x="300.0" y="60.0"/></graphics>
 <name><value>action.Back.PassBackToKeeper</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.PassBackToKeeper.running">
 <graphics><position x="460.0" y="540.0"/></graphics>
 <name><value>Back.PlayTheBall.PassBackToKeeper.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefHasBall">
 <graphics><position x="140.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_Back.DefHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.PassOrClear.Clear.taken">
 <graphics><position x="460.0" y="620.0"/></graphics>
 <name><value>Back.PlayTheBall.PassOrClear.Clear.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.after.ClearBallUpfield">
 <graphics><position x="460.0" y="700.0"/></graphics>
 <name><value>Back.PlayTheBall.after.ClearBallUpfield</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.ClearBallUpfield">
 <graphics><position x="300.0" y="140.0"/></graphics>
 <name><value>action.Back.ClearBallUpfield</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.ClearBallUpfield.running">
 <graphics><position x="460.0" y="780.0"/></graphics>
 <name><value>Back.PlayTheBall.ClearBallUpfield.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="60.0" y="140.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Back.ReleaseBall">
 <graphics><position x="620.0" y="60.0"/></graphics>
 <name><value>task.Back.ReleaseBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.ReleaseBall.begin">
 <graphics><position x="460.0" y="860.0"/></graphics>
 <name><value>Back.ReleaseBall.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.ReleaseBall.end">
 <graphics><position x="460.0" y="940.0"/></graphics>
 <name><value>Back.ReleaseBall.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.LetBallGo">
 <graphics><position x="300.0" y="220.0"/></graphics>
 <name><value>action.Back.LetBallGo</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.ReleaseBall.LetBallGo.running">
 <graphics><position x="460.0" y="1020.0"/></graphics>
 <name><value>Back.ReleaseBall.LetBallGo.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held">
 <graphics><position x="460.0" y="1100.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKHasBall">
 <graphics><position x="140.0" y="140.0"/></graphics>
 <name><value>predicate.Keeper.GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.GetOpen">
 <graphics><position x="300.0" y="300.0"/></graphics>
 <name><value>action.Back.GetOpen</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.GetOpen.running">
 <graphics><position x="460.0" y="1180.0"/></graphics>
 <name><value>Back.DefenderTask.GetOpen.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKHasBall">
 <graphics><position x="60.0" y="220.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held">
 <graphics><position x="460.0" y="1260.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="140.0" y="220.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Back.Engage">
 <graphics><position x="700.0" y="60.0"/></graphics>
 <name><value>task.Back.Engage</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.begin">
 <graphics><position x="460.0" y="1340.0"/></graphics>
 <name><value>Back.Engage.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.end">
 <graphics><position x="460.0" y="1420.0"/></graphics>
 <name><value>Back.Engage.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.after.MarkAttacker">
 <graphics><position x="460.0" y="1500.0"/></graphics>
 <name><value>Back.Engage.after.MarkAttacker</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.MarkAttacker">
 <graphics><position x="300.0" y="380.0"/></graphics>
 <name><value>action.Back.MarkAttacker</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.MarkAttacker.running">
 <graphics><position x="460.0" y="1580.0"/></graphics>
 <name><value>Back.Engage.MarkAttacker.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefMarking">
 <graphics><position x="140.0" y="300.0"/></graphics>
 <name><value>predicate.Back.DefMarking</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="60.0" y="300.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.TackleAttacker">
 <graphics><position x="300.0" y="460.0"/></graphics>
 <name><value>action.Back.TackleAttacker</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.TackleAttacker.running">
 <graphics><position x="460.0" y="1660.0"/></graphics>
 <name><value>Back.Engage.TackleAttacker.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefMarking">
 <graphics><position x="60.0" y="380.0"/></graphics>
 <name><value>predicate.NOT_Back.DefMarking</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held">
 <graphics><position x="460.0" y="1740.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.HoldZone">
 <graphics><position x="300.0" y="540.0"/></graphics>
 <name><value>action.Back.HoldZone</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.HoldZone.running">
 <graphics><position x="460.0" y="1820.0"/></graphics>
 <name><value>Back.DefenderTask.HoldZone.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="Back.DefenderTask.when.DefHasBall">
 <graphics><position x="460.0" y="1900.0"/></graphics>
 <name><value>Back.DefenderTask.when.DefHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.call.PlayTheBall">
 <graphics><position x="460.0" y="1980.0"/></graphics>
 <name><value>Back.DefenderTask.call.PlayTheBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.PassOrClear.PassBack">
 <graphics><position x="540.0" y="140.0"/></graphics>
 <name><value>Back.PlayTheBall.PassOrClear.PassBack</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.start.PassBackToKeeper">
 <graphics><position x="540.0" y="220.0"/></graphics>
 <name><value>Back.PlayTheBall.start.PassBackToKeeper</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.stop.PassBackToKeeper">
 <graphics><position x="540.0" y="300.0"/></graphics>
 <name><value>Back.PlayTheBall.stop.PassBackToKeeper</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.PassOrClear.Clear">
 <graphics><position x="540.0" y="380.0"/></graphics>
 <name><value>Back.PlayTheBall.PassOrClear.Clear</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.start.ClearBallUpfield">
 <graphics><position x="540.0" y="460.0"/></graphics>
 <name><value>Back.PlayTheBall.start.ClearBallUpfield</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.stop.ClearBallUpfield">
 <graphics><position x="540.0" y="540.0"/></graphics>
 <name><value>Back.PlayTheBall.stop.ClearBallUpfield</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.stop.ClearBallUpfield_2">
 <graphics><position x="540.0" y="620.0"/></graphics>
 <name><value>Back.PlayTheBall.stop.ClearBallUpfield#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.call.ReleaseBall">
 <graphics><position x="540.0" y="700.0"/></graphics>
 <name><value>Back.PlayTheBall.call.ReleaseBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ReleaseBall.start.LetBallGo">
 <graphics><position x="540.0" y="780.0"/></graphics>
 <name><value>Back.ReleaseBall.start.LetBallGo</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ReleaseBall.stop.LetBallGo">
 <graphics><position x="540.0" y="860.0"/></graphics>
 <name><value>Back.ReleaseBall.stop.LetBallGo</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ReleaseBall.finish">
 <graphics><position x="540.0" y="940.0"/></graphics>
 <name><value>Back.ReleaseBall.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.finish">
 <graphics><position x="540.0" y="1020.0"/></graphics>
 <name><value>Back.PlayTheBall.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall">
 <graphics><position x="540.0" y="1100.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.start.GetOpen">
 <graphics><position x="540.0" y="1180.0"/></graphics>
 <name><value>Back.DefenderTask.start.GetOpen</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.stop.GetOpen">
 <graphics><position x="540.0" y="1260.0"/></graphics>
 <name><value>Back.DefenderTask.stop.GetOpen</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea">
 <graphics><position x="540.0" y="1340.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.call.Engage">
 <graphics><position x="540.0" y="1420.0"/></graphics>
 <name><value>Back.DefenderTask.call.Engage</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.start.MarkAttacker">
 <graphics><position x="540.0" y="1500.0"/></graphics>
 <name><value>Back.Engage.start.MarkAttacker</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.stop.MarkAttacker">
 <graphics><position x="540.0" y="1580.0"/></graphics>
 <name><value>Back.Engage.stop.MarkAttacker</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.stop.MarkAttacker_2">
 <graphics><position x="540.0" y="1660.0"/></graphics>
 <name><value>Back.Engage.stop.MarkAttacker#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.start.TackleAttacker">
 <graphics><position x="540.0" y="1740.0"/></graphics>
 <name><value>Back.Engage.start.TackleAttacker</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.stop.TackleAttacker">
 <graphics><position x="540.0" y="1820.0"/></graphics>
 <name><value>Back.Engage.stop.TackleAttacker</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.stop.TackleAttacker_2">
 <graphics><position x="540.0" y="1900.0"/></graphics>
 <name><value>Back.Engage.stop.TackleAttacker#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.finish">
 <graphics><position x="540.0" y="1980.0"/></graphics>
 <name><value>Back.Engage.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea">
 <graphics><position x="620.0" y="140.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.start.HoldZone">
 <graphics><position x="620.0" y="220.0"/></graphics>
 <name><value>Back.DefenderTask.start.HoldZone</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.stop.HoldZone">
 <graphics><position x="620.0" y="300.0"/></graphics>
 <name><value>Back.DefenderTask.stop.HoldZone</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.stop.HoldZone_2">
 <graphics><position x="620.0" y="380.0"/></graphics>
 <name><value>Back.DefenderTask.stop.HoldZone#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.stop.HoldZone_3">
 <graphics><position x="620.0" y="460.0"/></graphics>
 <name><value>Back.DefenderTask.stop.HoldZone#3</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="Back.DefenderTask.begin to Back.DefenderTask.when.DefHasBall" source="Back.DefenderTask.begin" target="Back.DefenderTask.when.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefHasBall to Back.DefenderTask.when.DefHasBall" source="Back.DefHasBall" target="Back.DefenderTask.when.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.DefHasBall to Back.DefenderTask.when.DefHasBall.held" source="Back.DefenderTask.when.DefHasBall" target="Back.DefenderTask.when.DefHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.DefHasBall to Back.DefHasBall" source="Back.DefenderTask.when.DefHasBall" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.DefHasBall.held to Back.DefenderTask.call.PlayTheBall" source="Back.DefenderTask.when.DefHasBall.held" target="Back.DefenderTask.call.PlayTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.call.PlayTheBall to task.Back.PlayTheBall" source="Back.DefenderTask.call.PlayTheBall" target="task.Back.PlayTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.call.PlayTheBall to Back.PlayTheBall.begin" source="Back.DefenderTask.call.PlayTheBall" target="Back.PlayTheBall.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.begin to Back.PlayTheBall.PassOrClear.PassBack" source="Back.PlayTheBall.begin" target="Back.PlayTheBall.PassOrClear.PassBack"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.PassOrClear.PassBack to Back.PlayTheBall.PassOrClear.PassBack.taken" source="Back.PlayTheBall.PassOrClear.PassBack" target="Back.PlayTheBall.PassOrClear.PassBack.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.PassOrClear.PassBack.taken to Back.PlayTheBall.start.PassBackToKeeper" source="Back.PlayTheBall.PassOrClear.PassBack.taken" target="Back.PlayTheBall.start.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.start.PassBackToKeeper to action.Back.PassBackToKeeper" source="Back.PlayTheBall.start.PassBackToKeeper" target="action.Back.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.start.PassBackToKeeper to Back.PlayTheBall.PassBackToKeeper.running" source="Back.PlayTheBall.start.PassBackToKeeper" target="Back.PlayTheBall.PassBackToKeeper.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.PassBackToKeeper to Back.PlayTheBall.stop.PassBackToKeeper" source="action.Back.PassBackToKeeper" target="Back.PlayTheBall.stop.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.PassBackToKeeper.running to Back.PlayTheBall.stop.PassBackToKeeper" source="Back.PlayTheBall.PassBackToKeeper.running" target="Back.PlayTheBall.stop.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to Back.PlayTheBall.stop.PassBackToKeeper" source="NOT_Back.DefHasBall" target="Back.PlayTheBall.stop.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.stop.PassBackToKeeper to Back.PlayTheBall.end" source="Back.PlayTheBall.stop.PassBackToKeeper" target="Back.PlayTheBall.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.stop.PassBackToKeeper to NOT_Back.DefHasBall" source="Back.PlayTheBall.stop.PassBackToKeeper" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.begin to Back.PlayTheBall.PassOrClear.Clear" source="Back.PlayTheBall.begin" target="Back.PlayTheBall.PassOrClear.Clear"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.PassOrClear.Clear to Back.PlayTheBall.PassOrClear.Clear.taken" source="Back.PlayTheBall.PassOrClear.Clear" target="Back.PlayTheBall.PassOrClear.Clear.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.PassOrClear.Clear.taken to Back.PlayTheBall.start.ClearBallUpfield" source="Back.PlayTheBall.PassOrClear.Clear.taken" target="Back.PlayTheBall.start.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.start.ClearBallUpfield to action.Back.ClearBallUpfield" source="Back.PlayTheBall.start.ClearBallUpfield" target="action.Back.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.start.ClearBallUpfield to Back.PlayTheBall.ClearBallUpfield.running" source="Back.PlayTheBall.start.ClearBallUpfield" target="Back.PlayTheBall.ClearBallUpfield.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.ClearBallUpfield to Back.PlayTheBall.stop.ClearBallUpfield" source="action.Back.ClearBallUpfield" target="Back.PlayTheBall.stop.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.ClearBallUpfield.running to Back.PlayTheBall.stop.ClearBallUpfield" source="Back.PlayTheBall.ClearBallUpfield.running" target="Back.PlayTheBall.stop.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInOffGoal to Back.PlayTheBall.stop.ClearBallUpfield" source="BallInOffGoal" target="Back.PlayTheBall.stop.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.stop.ClearBallUpfield to Back.PlayTheBall.after.ClearBallUpfield" source="Back.PlayTheBall.stop.ClearBallUpfield" target="Back.PlayTheBall.after.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.stop.ClearBallUpfield to BallInOffGoal" source="Back.PlayTheBall.stop.ClearBallUpfield" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.ClearBallUpfield to Back.PlayTheBall.stop.ClearBallUpfield_2" source="action.Back.ClearBallUpfield" target="Back.PlayTheBall.stop.ClearBallUpfield_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.ClearBallUpfield.running to Back.PlayTheBall.stop.ClearBallUpfield_2" source="Back.PlayTheBall.ClearBallUpfield.running" target="Back.PlayTheBall.stop.ClearBallUpfield_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to Back.PlayTheBall.stop.ClearBallUpfield_2" source="NOT_Back.DefHasBall" target="Back.PlayTheBall.stop.ClearBallUpfield_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.stop.ClearBallUpfield_2 to Back.PlayTheBall.after.ClearBallUpfield" source="Back.PlayTheBall.stop.ClearBallUpfield_2" target="Back.PlayTheBall.after.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.stop.ClearBallUpfield_2 to NOT_Back.DefHasBall" source="Back.PlayTheBall.stop.ClearBallUpfield_2" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.after.ClearBallUpfield to Back.PlayTheBall.call.ReleaseBall" source="Back.PlayTheBall.after.ClearBallUpfield" target="Back.PlayTheBall.call.ReleaseBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.call.ReleaseBall to task.Back.ReleaseBall" source="Back.PlayTheBall.call.ReleaseBall" target="task.Back.ReleaseBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.call.ReleaseBall to Back.ReleaseBall.begin" source="Back.PlayTheBall.call.ReleaseBall" target="Back.ReleaseBall.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ReleaseBall.begin to Back.ReleaseBall.start.LetBallGo" source="Back.ReleaseBall.begin" target="Back.ReleaseBall.start.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ReleaseBall.start.LetBallGo to action.Back.LetBallGo" source="Back.ReleaseBall.start.LetBallGo" target="action.Back.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ReleaseBall.start.LetBallGo to Back.ReleaseBall.LetBallGo.running" source="Back.ReleaseBall.start.LetBallGo" target="Back.ReleaseBall.LetBallGo.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.LetBallGo to Back.ReleaseBall.stop.LetBallGo" source="action.Back.LetBallGo" target="Back.ReleaseBall.stop.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ReleaseBall.LetBallGo.running to Back.ReleaseBall.stop.LetBallGo" source="Back.ReleaseBall.LetBallGo.running" target="Back.ReleaseBall.stop.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to Back.ReleaseBall.stop.LetBallGo" source="NOT_Back.DefHasBall" target="Back.ReleaseBall.stop.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ReleaseBall.stop.LetBallGo to Back.ReleaseBall.end" source="Back.ReleaseBall.stop.LetBallGo" target="Back.ReleaseBall.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ReleaseBall.stop.LetBallGo to NOT_Back.DefHasBall" source="Back.ReleaseBall.stop.LetBallGo" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ReleaseBall.end to Back.ReleaseBall.finish" source="Back.ReleaseBall.end" target="Back.ReleaseBall.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Back.ReleaseBall to Back.ReleaseBall.finish" source="task.Back.ReleaseBall" target="Back.ReleaseBall.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ReleaseBall.finish to Back.PlayTheBall.end" source="Back.ReleaseBall.finish" target="Back.PlayTheBall.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.end to Back.PlayTheBall.finish" source="Back.PlayTheBall.end" target="Back.PlayTheBall.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Back.PlayTheBall to Back.PlayTheBall.finish" source="task.Back.PlayTheBall" target="Back.PlayTheBall.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.finish to Back.DefenderTask.begin" source="Back.PlayTheBall.finish" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.begin to Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" source="Back.DefenderTask.begin" target="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" source="NOT_Back.DefHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" source="Keeper.GKHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall to Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held" source="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall to NOT_Back.DefHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall to Keeper.GKHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held to Back.DefenderTask.start.GetOpen" source="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held" target="Back.DefenderTask.start.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.start.GetOpen to action.Back.GetOpen" source="Back.DefenderTask.start.GetOpen" target="action.Back.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.start.GetOpen to Back.DefenderTask.GetOpen.running" source="Back.DefenderTask.start.GetOpen" target="Back.DefenderTask.GetOpen.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.GetOpen to Back.DefenderTask.stop.GetOpen" source="action.Back.GetOpen" target="Back.DefenderTask.stop.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.GetOpen.running to Back.DefenderTask.stop.GetOpen" source="Back.DefenderTask.GetOpen.running" target="Back.DefenderTask.stop.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Back.DefenderTask.stop.GetOpen" source="NOT_Keeper.GKHasBall" target="Back.DefenderTask.stop.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.stop.GetOpen to Back.DefenderTask.begin" source="Back.DefenderTask.stop.GetOpen" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.stop.GetOpen to NOT_Keeper.GKHasBall" source="Back.DefenderTask.stop.GetOpen" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.begin to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" source="Back.DefenderTask.begin" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" source="NOT_Back.DefHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" source="NOT_Keeper.GKHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" source="BallInPenaltyArea" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea to NOT_Back.DefHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea to NOT_Keeper.GKHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea to BallInPenaltyArea" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held to Back.DefenderTask.call.Engage" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held" target="Back.DefenderTask.call.Engage"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.call.Engage to task.Back.Engage" source="Back.DefenderTask.call.Engage" target="task.Back.Engage"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.call.Engage to Back.Engage.begin" source="Back.DefenderTask.call.Engage" target="Back.Engage.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.begin to Back.Engage.start.MarkAttacker" source="Back.Engage.begin" target="Back.Engage.start.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.start.MarkAttacker to action.Back.MarkAttacker" source="Back.Engage.start.MarkAttacker" target="action.Back.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.start.MarkAttacker to Back.Engage.MarkAttacker.running" source="Back.Engage.start.MarkAttacker" target="Back.Engage.MarkAttacker.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.MarkAttacker to Back.Engage.stop.MarkAttacker" source="action.Back.MarkAttacker" target="Back.Engage.stop.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.MarkAttacker.running to Back.Engage.stop.MarkAttacker" source="Back.Engage.MarkAttacker.running" target="Back.Engage.stop.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefMarking to Back.Engage.stop.MarkAttacker" source="Back.DefMarking" target="Back.Engage.stop.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.stop.MarkAttacker to Back.Engage.after.MarkAttacker" source="Back.Engage.stop.MarkAttacker" target="Back.Engage.after.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.stop.MarkAttacker to Back.DefMarking" source="Back.Engage.stop.MarkAttacker" target="Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.MarkAttacker to Back.Engage.stop.MarkAttacker_2" source="action.Back.MarkAttacker" target="Back.Engage.stop.MarkAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.MarkAttacker.running to Back.Engage.stop.MarkAttacker_2" source="Back.Engage.MarkAttacker.running" target="Back.Engage.stop.MarkAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to Back.Engage.stop.MarkAttacker_2" source="NOT_BallInPenaltyArea" target="Back.Engage.stop.MarkAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.stop.MarkAttacker_2 to Back.Engage.after.MarkAttacker" source="Back.Engage.stop.MarkAttacker_2" target="Back.Engage.after.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.stop.MarkAttacker_2 to NOT_BallInPenaltyArea" source="Back.Engage.stop.MarkAttacker_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.after.MarkAttacker to Back.Engage.start.TackleAttacker" source="Back.Engage.after.MarkAttacker" target="Back.Engage.start.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.start.TackleAttacker to action.Back.TackleAttacker" source="Back.Engage.start.TackleAttacker" target="action.Back.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.start.TackleAttacker to Back.Engage.TackleAttacker.running" source="Back.Engage.start.TackleAttacker" target="Back.Engage.TackleAttacker.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.TackleAttacker to Back.Engage.stop.TackleAttacker" source="action.Back.TackleAttacker" target="Back.Engage.stop.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.TackleAttacker.running to Back.Engage.stop.TackleAttacker" source="Back.Engage.TackleAttacker.running" target="Back.Engage.stop.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefHasBall to Back.Engage.stop.TackleAttacker" source="Back.DefHasBall" target="Back.Engage.stop.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.stop.TackleAttacker to Back.Engage.end" source="Back.Engage.stop.TackleAttacker" target="Back.Engage.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.stop.TackleAttacker to Back.DefHasBall" source="Back.Engage.stop.TackleAttacker" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.TackleAttacker to Back.Engage.stop.TackleAttacker_2" source="action.Back.TackleAttacker" target="Back.Engage.stop.TackleAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.TackleAttacker.running to Back.Engage.stop.TackleAttacker_2" source="Back.Engage.TackleAttacker.running" target="Back.Engage.stop.TackleAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefMarking to Back.Engage.stop.TackleAttacker_2" source="NOT_Back.DefMarking" target="Back.Engage.stop.TackleAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.stop.TackleAttacker_2 to Back.Engage.end" source="Back.Engage.stop.TackleAttacker_2" target="Back.Engage.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.stop.TackleAttacker_2 to NOT_Back.DefMarking" source="Back.Engage.stop.TackleAttacker_2" target="NOT_Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.end to Back.Engage.finish" source="Back.Engage.end" target="Back.Engage.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Back.Engage to Back.Engage.finish" source="task.Back.Engage" target="Back.Engage.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.finish to Back.DefenderTask.begin" source="Back.Engage.finish" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.begin to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" source="Back.DefenderTask.begin" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" source="NOT_Back.DefHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" source="NOT_Keeper.GKHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" source="NOT_BallInPenaltyArea" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea to NOT_Back.DefHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea to NOT_Keeper.GKHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea to NOT_BallInPenaltyArea" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held to Back.DefenderTask.start.HoldZone" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held" target="Back.DefenderTask.start.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.start.HoldZone to action.Back.HoldZone" source="Back.DefenderTask.start.HoldZone" target="action.Back.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.start.HoldZone to Back.DefenderTask.HoldZone.running" source="Back.DefenderTask.start.HoldZone" target="Back.DefenderTask.HoldZone.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.HoldZone to Back.DefenderTask.stop.HoldZone" source="action.Back.HoldZone" target="Back.DefenderTask.stop.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.HoldZone.running to Back.DefenderTask.stop.HoldZone" source="Back.DefenderTask.HoldZone.running" target="Back.DefenderTask.stop.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to Back.DefenderTask.stop.HoldZone" source="BallInPenaltyArea" target="Back.DefenderTask.stop.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.stop.HoldZone to Back.DefenderTask.begin" source="Back.DefenderTask.stop.HoldZone" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.stop.HoldZone to BallInPenaltyArea" source="Back.DefenderTask.stop.HoldZone" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.HoldZone to Back.DefenderTask.stop.HoldZone_2" source="action.Back.HoldZone" target="Back.DefenderTask.stop.HoldZone_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.HoldZone.running to Back.DefenderTask.stop.HoldZone_2" source="Back.DefenderTask.HoldZone.running" target="Back.DefenderTask.stop.HoldZone_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to Back.DefenderTask.stop.HoldZone_2" source="Keeper.GKHasBall" target="Back.DefenderTask.stop.HoldZone_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.stop.HoldZone_2 to Back.DefenderTask.begin" source="Back.DefenderTask.stop.HoldZone_2" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.stop.HoldZone_2 to Keeper.GKHasBall" source="Back.DefenderTask.stop.HoldZone_2" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.HoldZone to Back.DefenderTask.stop.HoldZone_3" source="action.Back.HoldZone" target="Back.DefenderTask.stop.HoldZone_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.HoldZone.running to Back.DefenderTask.stop.HoldZone_3" source="Back.DefenderTask.HoldZone.running" target="Back.DefenderTask.stop.HoldZone_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefHasBall to Back.DefenderTask.stop.HoldZone_3" source="Back.DefHasBall" target="Back.DefenderTask.stop.HoldZone_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.stop.HoldZone_3 to Back.DefenderTask.begin" source="Back.DefenderTask.stop.HoldZone_3" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.stop.HoldZone_3 to Back.DefHasBall" source="Back.DefenderTask.stop.HoldZone_3" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
</net>
</pnml>
