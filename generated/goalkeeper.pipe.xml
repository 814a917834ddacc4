<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.GKTask" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="6088.0" y="170.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="6206.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="4588.0" y="1270.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="4741.0" y="1270.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="4764.0" y="2590.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="4931.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="5368.0" y="1270.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="5507.0" y="1270.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInGoal">
 <graphics><position x="4238.0" y="2590.0"/></graphics>
 <name><value>predicate.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInGoal">
 <graphics><position x="4342.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInCloseGoal">
 <graphics><position x="3028.0" y="2590.0"/></graphics>
 <name><value>predicate.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInCloseGoal">
 <graphics><position x="3167.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPenaltyArea">
 <graphics><position x="3612.0" y="2590.0"/></graphics>
 <name><value>predicate.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPenaltyArea">
 <graphics><position x="3765.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInOffGoal">
 <graphics><position x="3334.0" y="2590.0"/></graphics>
 <name><value>predicate.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInOffGoal">
 <graphics><position x="3459.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="5588.0" y="170.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="5741.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="5166.0" y="2590.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="5291.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="3946.0" y="2590.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="4078.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="2608.0" y="2920.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="2719.0" y="2920.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="3148.0" y="2040.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPosition">
 <graphics><position x="3280.0" y="2040.0"/></graphics>
 <name><value>predicate.NOT_GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStopped">
 <graphics><position x="228.0" y="5120.0"/></graphics>
 <name><value>predicate.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKStopped">
 <graphics><position x="339.0" y="5120.0"/></graphics>
 <name><value>predicate.NOT_GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameStart">
 <graphics><position x="3268.0" y="170.0"/></graphics>
 <name><value>predicate.GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameStart">
 <graphics><position x="68.0" y="5788.0"/></graphics>
 <name><value>predicate.NOT_GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameOver">
 <graphics><position x="2928.0" y="4350.0"/></graphics>
 <name><value>predicate.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameOver">
 <graphics><position x="3032.0" y="4350.0"/></graphics>
 <name><value>predicate.NOT_GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKSeeBall">
 <graphics><position x="4474.0" y="2590.0"/></graphics>
 <name><value>predicate.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKSeeBall">
 <graphics><position x="4585.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CloseTheShotAngle">
 <graphics><position x="16063.0" y="2370.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="15770.0" y="2700.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="15273.0" y="2700.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.DefendOnGoalLine">
 <graphics><position x="15854.0" y="2370.0"/></graphics>
 <name><value>action.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Go2HomePosition">
 <graphics><position x="14713.0" y="1820.0"/></graphics>
 <name><value>action.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.GoTowardsTheBall">
 <graphics><position x="15173.0" y="1600.0"/></graphics>
 <name><value>action.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.StopGK">
 <graphics><position x="12693.0" y="4900.0"/></graphics>
 <name><value>action.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.GKTask">
 <graphics><position x="12413.0" y="60.0"/></graphics>
 <name><value>task.GKTask</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.begin">
 <graphics><position x="15513.0" y="60.0"/></graphics>
 <name><value>GKTask.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="plan.done">
 <graphics><position x="12413.0" y="5670.0"/></graphics>
 <name><value>plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.end">
 <graphics><position x="12593.0" y="5450.0"/></graphics>
 <name><value>GKTask.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.after.loop">
 <graphics><position x="12593.0" y="4460.0"/></graphics>
 <name><value>GKTask.after.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.loop">
 <graphics><position x="12733.0" y="4130.0"/></graphics>
 <name><value>GKTask.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.when.NOT_GKHasBall.held">
 <graphics><position x="15433.0" y="390.0"/></graphics>
 <name><value>GKTask.when.NOT_GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.GKDefend">
 <graphics><position x="12904.0" y="610.0"/></graphics>
 <name><value>task.GKDefend</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.begin">
 <graphics><position x="15553.0" y="610.0"/></graphics>
 <name><value>GKDefend.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.end">
 <graphics><position x="15173.0" y="3910.0"/></graphics>
 <name><value>GKDefend.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.when.GKSeeBall.held">
 <graphics><position x="15333.0" y="830.0"/></graphics>
 <name><value>GKDefend.when.GKSeeBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.BallInterception">
 <graphics><position x="12933.0" y="1050.0"/></graphics>
 <name><value>task.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.begin">
 <graphics><position x="15613.0" y="1050.0"/></graphics>
 <name><value>BallInterception.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.end">
 <graphics><position x="15233.0" y="3690.0"/></graphics>
 <name><value>BallInterception.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.loop">
 <graphics><position x="15433.0" y="3470.0"/></graphics>
 <name><value>BallInterception.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="15793.0" y="1380.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="15382.0" y="1600.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.LeaveGoal">
 <graphics><position x="13613.0" y="1820.0"/></graphics>
 <name><value>task.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.begin">
 <graphics><position x="15513.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.end">
 <graphics><position x="15313.0" y="3250.0"/></graphics>
 <name><value>LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.loop">
 <graphics><position x="15653.0" y="3030.0"/></graphics>
 <name><value>LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="15553.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="15273.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="14913.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="15566.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickBall.running">
 <graphics><position x="16113.0" y="2700.0"/></graphics>
 <name><value>LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="14692.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CatchBall.running">
 <graphics><position x="15513.0" y="2700.0"/></graphics>
 <name><value>LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="16040.0" y="1600.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running">
 <graphics><position x="16933.0" y="1820.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="15709.0" y="1600.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition">
 <graphics><position x="16133.0" y="2150.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running">
 <graphics><position x="14925.0" y="1820.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="16279.0" y="2370.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="15113.0" y="1380.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.GoTowardsTheBall">
 <graphics><position x="13759.0" y="1820.0"/></graphics>
 <name><value>BallInterception.after.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.GoTowardsTheBall.running">
 <graphics><position x="13973.0" y="1600.0"/></graphics>
 <name><value>BallInterception.GoTowardsTheBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.CatchBall.running">
 <graphics><position x="13913.0" y="2150.0"/></graphics>
 <name><value>BallInterception.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInOffGoal.held">
 <graphics><position x="15455.0" y="1380.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition_2">
 <graphics><position x="15195.0" y="2150.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running_2">
 <graphics><position x="14318.0" y="1600.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="14333.0" y="2370.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.when.NOT_GKSeeBall.held">
 <graphics><position x="15587.0" y="830.0"/></graphics>
 <name><value>GKDefend.when.NOT_GKSeeBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.Go2HomePosition.running">
 <graphics><position x="13293.0" y="1050.0"/></graphics>
 <name><value>GKDefend.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.when.GKHasBall.held">
 <graphics><position x="13573.0" y="390.0"/></graphics>
 <name><value>GKTask.when.GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.DistributeBall2Teammates">
 <graphics><position x="12653.0" y="610.0"/></graphics>
 <name><value>task.DistributeBall2Teammates</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.begin">
 <graphics><position x="13693.0" y="610.0"/></graphics>
 <name><value>DistributeBall2Teammates.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.end">
 <graphics><position x="14753.0" y="3030.0"/></graphics>
 <name><value>DistributeBall2Teammates.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.KickBall.running">
 <graphics><position x="12913.0" y="830.0"/></graphics>
 <name><value>DistributeBall2Teammates.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.GKStop">
 <graphics><position x="12453.0" y="4680.0"/></graphics>
 <name><value>task.GKStop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.begin">
 <graphics><position x="12633.0" y="4680.0"/></graphics>
 <name><value>GKStop.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.end">
 <graphics><position x="12633.0" y="5230.0"/></graphics>
 <name><value>GKStop.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.StopGK.running">
 <graphics><position x="12493.0" y="4900.0"/></graphics>
 <name><value>GKStop.StopGK.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="OpponentAttacks">
 <graphics><position x="4821.0" y="2700.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="4121.0" y="2700.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="5691.0" y="2700.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="4728.0" y="1380.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="5328.0" y="1380.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="5544.0" y="1380.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="6428.0" y="280.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="4984.0" y="2700.0"/></graphics>
 <name><value>OpponentRecoversBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.35</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CaughtBallStops">
 <graphics><position x="68.0" y="280.0"/></graphics>
 <name><value>CaughtBallStops</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInGoal">
 <graphics><position x="5879.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal">
 <graphics><position x="4267.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInOffGoal">
 <graphics><position x="2108.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInGoal">
 <graphics><position x="2457.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea">
 <graphics><position x="2771.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInOffGoal">
 <graphics><position x="5172.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLeavesPosition">
 <graphics><position x="3428.0" y="2150.0"/></graphics>
 <name><value>GKLeavesPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallMovesAwayFromGK">
 <graphics><position x="4640.0" y="2700.0"/></graphics>
 <name><value>BallMovesAwayFromGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStartsMoving">
 <graphics><position x="2908.0" y="280.0"/></graphics>
 <name><value>GKStartsMoving</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GameEnds">
 <graphics><position x="3308.0" y="280.0"/></graphics>
 <name><value>GameEnds</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.000833</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLosesSightOfBall">
 <graphics><position x="5517.0" y="2700.0"/></graphics>
 <name><value>GKLosesSightOfBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKSeesBallAgain">
 <graphics><position x="3948.0" y="2700.0"/></graphics>
 <name><value>GKSeesBallAgain</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.GKClose2Ball">
 <graphics><position x="10516.0" y="2480.0"/></graphics>
 <name><value>CloseTheShotAngle.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.BallStopped">
 <graphics><position x="11838.0" y="2480.0"/></graphics>
 <name><value>CloseTheShotAngle.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.9</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="KickBall.NOT_GKHasBall">
 <graphics><position x="9859.0" y="2810.0"/></graphics>
 <name><value>KickBall.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CatchBall.GKHasBall">
 <graphics><position x="9678.0" y="2810.0"/></graphics>
 <name><value>CatchBall.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal">
 <graphics><position x="9438.0" y="2480.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea">
 <graphics><position x="10146.0" y="2480.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal">
 <graphics><position x="9804.0" y="2480.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.BallStopped">
 <graphics><position x="12089.0" y="2480.0"/></graphics>
 <name><value>DefendOnGoalLine.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.6</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Go2HomePosition.GKInPosition">
 <graphics><position x="9518.0" y="1930.0"/></graphics>
 <name><value>Go2HomePosition.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GoTowardsTheBall.GKClose2Ball">
 <graphics><position x="9318.0" y="1710.0"/></graphics>
 <name><value>GoTowardsTheBall.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="StopGK.GKStopped">
 <graphics><position x="6718.0" y="5010.0"/></graphics>
 <name><value>StopGK.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.when.NOT_GKHasBall">
 <graphics><position x="15628.0" y="280.0"/></graphics>
 <name><value>GKTask.when.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.GKDefend">
 <graphics><position x="15433.0" y="500.0"/></graphics>
 <name><value>GKTask.call.GKDefend</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.when.GKSeeBall">
 <graphics><position x="15413.0" y="720.0"/></graphics>
 <name><value>GKDefend.when.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.call.BallInterception">
 <graphics><position x="15333.0" y="940.0"/></graphics>
 <name><value>GKDefend.call.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInPenaltyArea">
 <graphics><position x="15720.0" y="1160.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T0">
 <graphics><position x="15762.0" y="1490.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.call.LeaveGoal">
 <graphics><position x="15153.0" y="1710.0"/></graphics>
 <name><value>BallInterception.call.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="15150.0" y="1930.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="15614.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="15273.0" y="2480.0"/></graphics>
 <name><value>LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.GKClose2Ball">
 <graphics><position x="14913.0" y="1930.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T1">
 <graphics><position x="15033.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.KickBall">
 <graphics><position x="15545.0" y="2480.0"/></graphics>
 <name><value>LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.KickBall">
 <graphics><position x="16267.0" y="2810.0"/></graphics>
 <name><value>LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T2">
 <graphics><position x="14453.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CatchBall">
 <graphics><position x="14691.0" y="2480.0"/></graphics>
 <name><value>LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall">
 <graphics><position x="15477.0" y="2810.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall_2">
 <graphics><position x="16037.0" y="2810.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.exit">
 <graphics><position x="15313.0" y="3140.0"/></graphics>
 <name><value>LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.again">
 <graphics><position x="16373.0" y="3140.0"/></graphics>
 <name><value>LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.finish">
 <graphics><position x="15333.0" y="3360.0"/></graphics>
 <name><value>LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T1">
 <graphics><position x="16326.0" y="1490.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine">
 <graphics><position x="15777.0" y="1710.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="16833.0" y="2480.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.Back">
 <graphics><position x="16037.0" y="1490.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition">
 <graphics><position x="15453.0" y="1710.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition">
 <graphics><position x="15756.0" y="1930.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="16133.0" y="2260.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="16133.0" y="2480.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInCloseGoal">
 <graphics><position x="15413.0" y="1160.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.GoTowardsTheBall">
 <graphics><position x="15113.0" y="1490.0"/></graphics>
 <name><value>BallInterception.start.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="14053.0" y="1710.0"/></graphics>
 <name><value>BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.CatchBall">
 <graphics><position x="13673.0" y="1930.0"/></graphics>
 <name><value>BallInterception.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall">
 <graphics><position x="14933.0" y="2810.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall_2">
 <graphics><position x="15198.0" y="2810.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInOffGoal">
 <graphics><position x="16041.0" y="1160.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition_2">
 <graphics><position x="15434.0" y="1490.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="15425.0" y="1930.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="15249.0" y="2260.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="14353.0" y="2480.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.exit">
 <graphics><position x="15233.0" y="3580.0"/></graphics>
 <name><value>BallInterception.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.again">
 <graphics><position x="15973.0" y="3580.0"/></graphics>
 <name><value>BallInterception.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.finish">
 <graphics><position x="15233.0" y="3800.0"/></graphics>
 <name><value>BallInterception.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.when.NOT_GKSeeBall">
 <graphics><position x="15693.0" y="720.0"/></graphics>
 <name><value>GKDefend.when.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.start.Go2HomePosition">
 <graphics><position x="15601.0" y="940.0"/></graphics>
 <name><value>GKDefend.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.stop.Go2HomePosition">
 <graphics><position x="14373.0" y="1930.0"/></graphics>
 <name><value>GKDefend.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.finish">
 <graphics><position x="15133.0" y="4020.0"/></graphics>
 <name><value>GKDefend.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.when.GKHasBall">
 <graphics><position x="15433.0" y="280.0"/></graphics>
 <name><value>GKTask.when.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.DistributeBall2Teammates">
 <graphics><position x="13573.0" y="500.0"/></graphics>
 <name><value>GKTask.call.DistributeBall2Teammates</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.start.KickBall">
 <graphics><position x="13693.0" y="720.0"/></graphics>
 <name><value>DistributeBall2Teammates.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.stop.KickBall">
 <graphics><position x="15703.0" y="2810.0"/></graphics>
 <name><value>DistributeBall2Teammates.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.finish">
 <graphics><position x="12733.0" y="3140.0"/></graphics>
 <name><value>DistributeBall2Teammates.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.loop.exit">
 <graphics><position x="12733.0" y="4240.0"/></graphics>
 <name><value>GKTask.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.loop.again">
 <graphics><position x="15473.0" y="4240.0"/></graphics>
 <name><value>GKTask.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.GKStop">
 <graphics><position x="12593.0" y="4570.0"/></graphics>
 <name><value>GKTask.call.GKStop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.start.StopGK">
 <graphics><position x="12633.0" y="4790.0"/></graphics>
 <name><value>GKStop.start.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.stop.StopGK">
 <graphics><position x="12633.0" y="5010.0"/></graphics>
 <name><value>GKStop.stop.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.finish">
 <graphics><position x="12593.0" y="5340.0"/></graphics>
 <name><value>GKStop.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.finish">
 <graphics><position x="12413.0" y="5560.0"/></graphics>
 <name><value>GKTask.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="NOT_GKHasBall to OpponentAttacks" source="NOT_GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2734.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2728.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="4405.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="4405.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="4836.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="4836.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4946.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4943.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4833.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4836.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5383.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="5380.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="5145.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="5145.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="5805.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="5805.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="5805.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="5805.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="5805.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="5805.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="5805.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="5805.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="5805.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="5805.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="5805.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="5805.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="5805.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="5805.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="5805.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="5805.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="5805.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="5805.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="5805.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="5805.0" y="2526.0" curvePoint="false"/>
 <arcpath id="024" x="5143.0" y="2582.0" curvePoint="false"/>
 <arcpath id="025" x="5143.0" y="2636.0" curvePoint="false"/>
 <arcpath id="026" x="4845.0" y="2692.0" curvePoint="false"/>
 <arcpath id="027" x="4836.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_GKHasBall" source="OpponentAttacks" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4836.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4836.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="4405.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="4405.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="2728.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="2734.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4836.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4827.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4781.4" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4779.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4836.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4839.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="5133.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="5133.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="5765.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="5765.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="5765.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="5765.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="5765.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="5765.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="5765.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="5765.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="5765.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="5765.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="5765.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="5765.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="5765.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="5765.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="5765.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="5765.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="5765.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="5765.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="5765.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="5765.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="5105.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="5105.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="5522.0" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="5522.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4779.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4771.8" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4139.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4136.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5306.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="5297.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4145.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4136.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentShoots" source="NOT_GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2734.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2722.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="4105.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="4105.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="4136.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="4136.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5756.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5750.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="5205.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="5205.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="5125.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="5125.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="5125.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="5125.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="5125.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="5125.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="5125.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="5125.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="4945.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="4945.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="4945.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="4945.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="4945.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="4945.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="4945.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="4945.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="4545.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="4545.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="4325.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="4325.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="4325.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="4325.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="4325.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="4325.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="4325.0" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="4325.0" y="1756.0" curvePoint="false"/>
 <arcpath id="030" x="4125.0" y="1812.0" curvePoint="false"/>
 <arcpath id="031" x="4125.0" y="1866.0" curvePoint="false"/>
 <arcpath id="032" x="3965.0" y="1922.0" curvePoint="false"/>
 <arcpath id="033" x="3965.0" y="1976.0" curvePoint="false"/>
 <arcpath id="034" x="3965.0" y="2032.0" curvePoint="false"/>
 <arcpath id="035" x="3965.0" y="2086.0" curvePoint="false"/>
 <arcpath id="036" x="3965.0" y="2142.0" curvePoint="false"/>
 <arcpath id="037" x="3965.0" y="2196.0" curvePoint="false"/>
 <arcpath id="038" x="3965.0" y="2252.0" curvePoint="false"/>
 <arcpath id="039" x="3965.0" y="2306.0" curvePoint="false"/>
 <arcpath id="040" x="3965.0" y="2362.0" curvePoint="false"/>
 <arcpath id="041" x="3965.0" y="2416.0" curvePoint="false"/>
 <arcpath id="042" x="3965.0" y="2472.0" curvePoint="false"/>
 <arcpath id="043" x="3965.0" y="2526.0" curvePoint="false"/>
 <arcpath id="044" x="4751.0" y="2582.0" curvePoint="false"/>
 <arcpath id="045" x="4751.0" y="2636.0" curvePoint="false"/>
 <arcpath id="046" x="4751.0" y="2652.0" curvePoint="false"/>
 <arcpath id="047" x="4133.0" y="2652.0" curvePoint="false"/>
 <arcpath id="048" x="4133.0" y="2692.0" curvePoint="false"/>
 <arcpath id="049" x="4136.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4136.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4139.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4771.8" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4779.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4136.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4145.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="5297.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="5306.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_GKHasBall" source="OpponentShoots" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4136.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4136.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="4105.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="4105.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="2722.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="2734.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4136.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4127.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4127.0" y="2648.0" curvePoint="false"/>
 <arcpath id="003" x="4741.0" y="2648.0" curvePoint="false"/>
 <arcpath id="004" x="4741.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="4741.0" y="2582.0" curvePoint="false"/>
 <arcpath id="006" x="3905.0" y="2526.0" curvePoint="false"/>
 <arcpath id="007" x="3905.0" y="2472.0" curvePoint="false"/>
 <arcpath id="008" x="3905.0" y="2416.0" curvePoint="false"/>
 <arcpath id="009" x="3905.0" y="2362.0" curvePoint="false"/>
 <arcpath id="010" x="3905.0" y="2306.0" curvePoint="false"/>
 <arcpath id="011" x="3905.0" y="2252.0" curvePoint="false"/>
 <arcpath id="012" x="3905.0" y="2196.0" curvePoint="false"/>
 <arcpath id="013" x="3905.0" y="2142.0" curvePoint="false"/>
 <arcpath id="014" x="3905.0" y="2086.0" curvePoint="false"/>
 <arcpath id="015" x="3905.0" y="2032.0" curvePoint="false"/>
 <arcpath id="016" x="3905.0" y="1976.0" curvePoint="false"/>
 <arcpath id="017" x="3905.0" y="1922.0" curvePoint="false"/>
 <arcpath id="018" x="4085.0" y="1866.0" curvePoint="false"/>
 <arcpath id="019" x="4085.0" y="1812.0" curvePoint="false"/>
 <arcpath id="020" x="4285.0" y="1756.0" curvePoint="false"/>
 <arcpath id="021" x="4285.0" y="1702.0" curvePoint="false"/>
 <arcpath id="022" x="4285.0" y="1646.0" curvePoint="false"/>
 <arcpath id="023" x="4285.0" y="1592.0" curvePoint="false"/>
 <arcpath id="024" x="4285.0" y="1536.0" curvePoint="false"/>
 <arcpath id="025" x="4285.0" y="1482.0" curvePoint="false"/>
 <arcpath id="026" x="4285.0" y="1426.0" curvePoint="false"/>
 <arcpath id="027" x="4285.0" y="1372.0" curvePoint="false"/>
 <arcpath id="028" x="3845.0" y="1316.0" curvePoint="false"/>
 <arcpath id="029" x="3845.0" y="1262.0" curvePoint="false"/>
 <arcpath id="030" x="3145.0" y="1206.0" curvePoint="false"/>
 <arcpath id="031" x="3145.0" y="1152.0" curvePoint="false"/>
 <arcpath id="032" x="3405.0" y="1096.0" curvePoint="false"/>
 <arcpath id="033" x="3405.0" y="1042.0" curvePoint="false"/>
 <arcpath id="034" x="3405.0" y="986.0" curvePoint="false"/>
 <arcpath id="035" x="3405.0" y="932.0" curvePoint="false"/>
 <arcpath id="036" x="3405.0" y="876.0" curvePoint="false"/>
 <arcpath id="037" x="3405.0" y="822.0" curvePoint="false"/>
 <arcpath id="038" x="3585.0" y="766.0" curvePoint="false"/>
 <arcpath id="039" x="3585.0" y="712.0" curvePoint="false"/>
 <arcpath id="040" x="3585.0" y="656.0" curvePoint="false"/>
 <arcpath id="041" x="3585.0" y="602.0" curvePoint="false"/>
 <arcpath id="042" x="3585.0" y="546.0" curvePoint="false"/>
 <arcpath id="043" x="3585.0" y="492.0" curvePoint="false"/>
 <arcpath id="044" x="3585.0" y="436.0" curvePoint="false"/>
 <arcpath id="045" x="3585.0" y="382.0" curvePoint="false"/>
 <arcpath id="046" x="3665.0" y="326.0" curvePoint="false"/>
 <arcpath id="047" x="3665.0" y="272.0" curvePoint="false"/>
 <arcpath id="048" x="5600.6" y="216.0" curvePoint="false"/>
 <arcpath id="049" x="5603.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5603.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5615.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="6620.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="6620.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="6565.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="6565.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="6565.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="6565.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="6565.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="6565.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="6565.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="6565.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="6565.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="6565.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="6565.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="6565.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="6565.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="6565.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="6565.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="6565.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="6565.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="6565.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="6545.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="6545.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="6545.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="6545.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="6545.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="6545.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="6545.0" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="6545.0" y="1756.0" curvePoint="false"/>
 <arcpath id="030" x="6545.0" y="1812.0" curvePoint="false"/>
 <arcpath id="031" x="6545.0" y="1866.0" curvePoint="false"/>
 <arcpath id="032" x="6545.0" y="1922.0" curvePoint="false"/>
 <arcpath id="033" x="6545.0" y="1976.0" curvePoint="false"/>
 <arcpath id="034" x="6545.0" y="2032.0" curvePoint="false"/>
 <arcpath id="035" x="6545.0" y="2086.0" curvePoint="false"/>
 <arcpath id="036" x="6545.0" y="2142.0" curvePoint="false"/>
 <arcpath id="037" x="6545.0" y="2196.0" curvePoint="false"/>
 <arcpath id="038" x="6545.0" y="2252.0" curvePoint="false"/>
 <arcpath id="039" x="6545.0" y="2306.0" curvePoint="false"/>
 <arcpath id="040" x="6545.0" y="2362.0" curvePoint="false"/>
 <arcpath id="041" x="6545.0" y="2416.0" curvePoint="false"/>
 <arcpath id="042" x="6545.0" y="2472.0" curvePoint="false"/>
 <arcpath id="043" x="6545.0" y="2526.0" curvePoint="false"/>
 <arcpath id="044" x="6545.0" y="2582.0" curvePoint="false"/>
 <arcpath id="045" x="6545.0" y="2636.0" curvePoint="false"/>
 <arcpath id="046" x="5708.4" y="2692.0" curvePoint="false"/>
 <arcpath id="047" x="5706.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5306.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="5315.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="5703.6" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="5706.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallReachesCloseGoal" source="NOT_GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2734.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2738.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="4645.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="4645.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="5706.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="5706.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4756.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="4762.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="6585.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="6585.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="6585.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="6585.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="6585.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="6585.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="6585.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="6585.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="6585.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="6585.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="6585.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="6585.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="6585.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="6585.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="6585.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="6585.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="6585.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="6585.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="6585.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="6585.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="6585.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="6585.0" y="2526.0" curvePoint="false"/>
 <arcpath id="024" x="6585.0" y="2582.0" curvePoint="false"/>
 <arcpath id="025" x="6585.0" y="2636.0" curvePoint="false"/>
 <arcpath id="026" x="5713.2" y="2692.0" curvePoint="false"/>
 <arcpath id="027" x="5706.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4779.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4786.2" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="5694.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="5706.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5706.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5708.4" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="6545.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="6545.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="6545.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="6545.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="6545.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="6545.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="6545.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="6545.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="6545.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="6545.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="6545.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="6545.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="6545.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="6545.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="6545.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="6545.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="6545.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="6545.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="6545.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="6545.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="6545.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="6545.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="6545.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="6545.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="6565.0" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="6565.0" y="1262.0" curvePoint="false"/>
 <arcpath id="028" x="6565.0" y="1206.0" curvePoint="false"/>
 <arcpath id="029" x="6565.0" y="1152.0" curvePoint="false"/>
 <arcpath id="030" x="6565.0" y="1096.0" curvePoint="false"/>
 <arcpath id="031" x="6565.0" y="1042.0" curvePoint="false"/>
 <arcpath id="032" x="6565.0" y="986.0" curvePoint="false"/>
 <arcpath id="033" x="6565.0" y="932.0" curvePoint="false"/>
 <arcpath id="034" x="6565.0" y="876.0" curvePoint="false"/>
 <arcpath id="035" x="6565.0" y="822.0" curvePoint="false"/>
 <arcpath id="036" x="6565.0" y="766.0" curvePoint="false"/>
 <arcpath id="037" x="6565.0" y="712.0" curvePoint="false"/>
 <arcpath id="038" x="6565.0" y="656.0" curvePoint="false"/>
 <arcpath id="039" x="6565.0" y="602.0" curvePoint="false"/>
 <arcpath id="040" x="6565.0" y="546.0" curvePoint="false"/>
 <arcpath id="041" x="6565.0" y="492.0" curvePoint="false"/>
 <arcpath id="042" x="6565.0" y="436.0" curvePoint="false"/>
 <arcpath id="043" x="6565.0" y="382.0" curvePoint="false"/>
 <arcpath id="044" x="6620.0" y="326.0" curvePoint="false"/>
 <arcpath id="045" x="6620.0" y="272.0" curvePoint="false"/>
 <arcpath id="046" x="5615.0" y="216.0" curvePoint="false"/>
 <arcpath id="047" x="5603.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5706.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5703.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="5315.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="5306.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_GKHasBall" source="BallReachesCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5706.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5706.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="4645.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="4645.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="2738.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="2734.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5706.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5718.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="6625.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="6625.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="6625.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="6625.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="6625.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="6625.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="6625.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="6625.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="6625.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="6625.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="6625.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="6625.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="6625.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="6625.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="6625.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="6625.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="6625.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="6625.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="6625.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="6625.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="6625.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="6625.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="6625.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="6625.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="4615.0" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="4603.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5706.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5698.8" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4949.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4946.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5603.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5605.4" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="5445.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="5445.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="5445.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="5445.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="5445.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="5445.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="5445.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="5445.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="5445.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="5445.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="5445.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="5445.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="5445.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="5445.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="5445.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="5445.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="5445.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="5445.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="4925.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="4925.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="4743.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="4743.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5306.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="5300.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="5945.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="5945.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="5945.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="5945.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="5945.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="5945.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="5945.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="5945.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="5945.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="5945.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="5945.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="5945.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="5945.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="5945.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="5945.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="5945.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="5945.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="5945.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="5945.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="5945.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="4746.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="4743.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallEntersGoal" source="NOT_GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2734.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2724.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="4185.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="4185.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="4627.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="4627.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="5123.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="5123.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="5305.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="5305.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="5305.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="5305.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="5305.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="5305.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="5305.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="5305.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="5305.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="5305.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="5305.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="5305.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="5305.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="5305.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="5305.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="5305.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="5305.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="5305.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="5305.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="5305.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="4740.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="4743.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6221.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="6221.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="5485.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="5485.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="5485.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="5485.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="5485.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="5485.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="5485.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="5485.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="5485.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="5485.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="5485.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="5485.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="5485.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="5485.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="5485.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="5485.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="5485.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="5485.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="4965.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="4965.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="4749.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="4743.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4603.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="4600.6" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="4731.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="4743.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4743.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4743.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="4925.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="4925.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="5445.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="5445.0" y="1152.0" curvePoint="false"/>
 <arcpath id="006" x="5445.0" y="1096.0" curvePoint="false"/>
 <arcpath id="007" x="5445.0" y="1042.0" curvePoint="false"/>
 <arcpath id="008" x="5445.0" y="986.0" curvePoint="false"/>
 <arcpath id="009" x="5445.0" y="932.0" curvePoint="false"/>
 <arcpath id="010" x="5445.0" y="876.0" curvePoint="false"/>
 <arcpath id="011" x="5445.0" y="822.0" curvePoint="false"/>
 <arcpath id="012" x="5445.0" y="766.0" curvePoint="false"/>
 <arcpath id="013" x="5445.0" y="712.0" curvePoint="false"/>
 <arcpath id="014" x="5445.0" y="656.0" curvePoint="false"/>
 <arcpath id="015" x="5445.0" y="602.0" curvePoint="false"/>
 <arcpath id="016" x="5445.0" y="546.0" curvePoint="false"/>
 <arcpath id="017" x="5445.0" y="492.0" curvePoint="false"/>
 <arcpath id="018" x="5445.0" y="436.0" curvePoint="false"/>
 <arcpath id="019" x="5445.0" y="382.0" curvePoint="false"/>
 <arcpath id="020" x="5445.0" y="326.0" curvePoint="false"/>
 <arcpath id="021" x="5445.0" y="272.0" curvePoint="false"/>
 <arcpath id="022" x="5605.4" y="216.0" curvePoint="false"/>
 <arcpath id="023" x="5603.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4743.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4746.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="5945.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="5945.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="5945.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="5945.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="5945.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="5945.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="5945.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="5945.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="5945.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="5945.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="5945.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="5945.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="5945.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="5945.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="5945.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="5945.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="5945.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="5945.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="5945.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="5945.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="5300.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="5306.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_GKHasBall" source="BallEntersGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4743.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4740.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="5305.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="5305.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="5305.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="5305.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="5305.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="5305.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="5305.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="5305.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="5305.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="5305.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="5305.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="5305.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="5305.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="5305.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="5305.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="5305.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="5305.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="5305.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="5305.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="5305.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="5123.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="5123.0" y="2636.0" curvePoint="false"/>
 <arcpath id="024" x="4627.0" y="2692.0" curvePoint="false"/>
 <arcpath id="025" x="4627.0" y="2746.0" curvePoint="false"/>
 <arcpath id="026" x="4185.0" y="2802.0" curvePoint="false"/>
 <arcpath id="027" x="4185.0" y="2856.0" curvePoint="false"/>
 <arcpath id="028" x="2724.0" y="2912.0" curvePoint="false"/>
 <arcpath id="029" x="2734.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4743.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4755.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="5005.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="5005.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="5525.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="5525.0" y="1152.0" curvePoint="false"/>
 <arcpath id="006" x="5525.0" y="1096.0" curvePoint="false"/>
 <arcpath id="007" x="5525.0" y="1042.0" curvePoint="false"/>
 <arcpath id="008" x="5525.0" y="986.0" curvePoint="false"/>
 <arcpath id="009" x="5525.0" y="932.0" curvePoint="false"/>
 <arcpath id="010" x="5525.0" y="876.0" curvePoint="false"/>
 <arcpath id="011" x="5525.0" y="822.0" curvePoint="false"/>
 <arcpath id="012" x="5525.0" y="766.0" curvePoint="false"/>
 <arcpath id="013" x="5525.0" y="712.0" curvePoint="false"/>
 <arcpath id="014" x="5525.0" y="656.0" curvePoint="false"/>
 <arcpath id="015" x="5525.0" y="602.0" curvePoint="false"/>
 <arcpath id="016" x="5525.0" y="546.0" curvePoint="false"/>
 <arcpath id="017" x="5525.0" y="492.0" curvePoint="false"/>
 <arcpath id="018" x="5525.0" y="436.0" curvePoint="false"/>
 <arcpath id="019" x="5525.0" y="382.0" curvePoint="false"/>
 <arcpath id="020" x="5525.0" y="326.0" curvePoint="false"/>
 <arcpath id="021" x="5525.0" y="272.0" curvePoint="false"/>
 <arcpath id="022" x="6103.0" y="216.0" curvePoint="false"/>
 <arcpath id="023" x="6103.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4743.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4737.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="4750.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="4756.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5756.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5756.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="5905.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="5905.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="5905.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="5905.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="5905.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="5905.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="5905.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="5905.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="5905.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="5905.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="5905.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="5905.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="5905.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="5905.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="5905.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="5905.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="5905.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="5905.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="5905.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="5905.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="5349.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="5343.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallClearedFromCloseGoal" source="NOT_GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2734.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2730.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="4445.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="4445.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="4971.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="4971.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="5153.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="5153.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="6185.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="6185.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="6185.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="6185.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="6185.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="6185.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="6185.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="6185.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="6185.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="6185.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="6185.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="6185.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="6185.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="6185.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="6185.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="6185.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="6185.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="6185.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="6185.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="6185.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="5343.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="5343.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4946.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4937.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6325.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6325.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="6325.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="6325.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="6325.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="6325.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="6325.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="6325.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="6325.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="6325.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="6325.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="6325.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="6325.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="6325.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="6325.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="6325.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="6325.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="6325.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="6325.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="6325.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="5349.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="5343.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4603.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="4605.4" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="5337.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="5343.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5343.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="5349.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="5905.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="5905.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="5905.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="5905.0" y="1152.0" curvePoint="false"/>
 <arcpath id="006" x="5905.0" y="1096.0" curvePoint="false"/>
 <arcpath id="007" x="5905.0" y="1042.0" curvePoint="false"/>
 <arcpath id="008" x="5905.0" y="986.0" curvePoint="false"/>
 <arcpath id="009" x="5905.0" y="932.0" curvePoint="false"/>
 <arcpath id="010" x="5905.0" y="876.0" curvePoint="false"/>
 <arcpath id="011" x="5905.0" y="822.0" curvePoint="false"/>
 <arcpath id="012" x="5905.0" y="766.0" curvePoint="false"/>
 <arcpath id="013" x="5905.0" y="712.0" curvePoint="false"/>
 <arcpath id="014" x="5905.0" y="656.0" curvePoint="false"/>
 <arcpath id="015" x="5905.0" y="602.0" curvePoint="false"/>
 <arcpath id="016" x="5905.0" y="546.0" curvePoint="false"/>
 <arcpath id="017" x="5905.0" y="492.0" curvePoint="false"/>
 <arcpath id="018" x="5905.0" y="436.0" curvePoint="false"/>
 <arcpath id="019" x="5905.0" y="382.0" curvePoint="false"/>
 <arcpath id="020" x="5905.0" y="326.0" curvePoint="false"/>
 <arcpath id="021" x="5905.0" y="272.0" curvePoint="false"/>
 <arcpath id="022" x="5756.0" y="216.0" curvePoint="false"/>
 <arcpath id="023" x="5756.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_GKHasBall" source="BallClearedFromCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5343.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="5343.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="6185.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="6185.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="6185.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="6185.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="6185.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="6185.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="6185.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="6185.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="6185.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="6185.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="6185.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="6185.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="6185.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="6185.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="6185.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="6185.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="6185.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="6185.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="6185.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="6185.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="5153.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="5153.0" y="2636.0" curvePoint="false"/>
 <arcpath id="024" x="4971.0" y="2692.0" curvePoint="false"/>
 <arcpath id="025" x="4971.0" y="2746.0" curvePoint="false"/>
 <arcpath id="026" x="4445.0" y="2802.0" curvePoint="false"/>
 <arcpath id="027" x="4445.0" y="2856.0" curvePoint="false"/>
 <arcpath id="028" x="2730.0" y="2912.0" curvePoint="false"/>
 <arcpath id="029" x="2734.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5343.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="5337.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="4625.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="4625.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="4625.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="4625.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="4625.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="4625.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="4425.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="4425.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="4265.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="4265.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="4265.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="4265.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="4265.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="4265.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="4265.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="4265.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="4265.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="4265.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="4265.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="4265.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="4779.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="4779.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5343.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="5343.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="4756.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="4756.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5756.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5762.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="6085.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="6085.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="6085.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="6085.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="6085.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="6085.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="6085.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="6085.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="6085.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="6085.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="6085.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="6085.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="6085.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="6085.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="6085.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="6085.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="6085.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="6085.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="6085.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="6085.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="5565.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="5559.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallLeavesPenaltyArea" source="NOT_GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2734.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2734.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="4565.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="4565.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="5504.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="5504.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="6465.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="6465.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="6465.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="6465.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="6465.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="6465.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="6465.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="6465.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="6465.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="6465.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="6465.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="6465.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="6465.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="6465.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="6465.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="6465.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="6465.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="6465.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="6465.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="6465.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="6465.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="6465.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="5565.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="5559.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5522.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="5528.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="5559.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="5559.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4779.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4773.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="4185.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="4185.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="4185.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="4185.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="4185.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="4185.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="4185.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="4185.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="4185.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="4185.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="4185.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="4185.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="4345.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="4345.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="4545.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="4545.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="4545.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="4545.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="4545.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="4545.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="5553.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="5559.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5559.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="5565.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="6085.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="6085.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="6085.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="6085.0" y="1152.0" curvePoint="false"/>
 <arcpath id="006" x="6085.0" y="1096.0" curvePoint="false"/>
 <arcpath id="007" x="6085.0" y="1042.0" curvePoint="false"/>
 <arcpath id="008" x="6085.0" y="986.0" curvePoint="false"/>
 <arcpath id="009" x="6085.0" y="932.0" curvePoint="false"/>
 <arcpath id="010" x="6085.0" y="876.0" curvePoint="false"/>
 <arcpath id="011" x="6085.0" y="822.0" curvePoint="false"/>
 <arcpath id="012" x="6085.0" y="766.0" curvePoint="false"/>
 <arcpath id="013" x="6085.0" y="712.0" curvePoint="false"/>
 <arcpath id="014" x="6085.0" y="656.0" curvePoint="false"/>
 <arcpath id="015" x="6085.0" y="602.0" curvePoint="false"/>
 <arcpath id="016" x="6085.0" y="546.0" curvePoint="false"/>
 <arcpath id="017" x="6085.0" y="492.0" curvePoint="false"/>
 <arcpath id="018" x="6085.0" y="436.0" curvePoint="false"/>
 <arcpath id="019" x="6085.0" y="382.0" curvePoint="false"/>
 <arcpath id="020" x="6085.0" y="326.0" curvePoint="false"/>
 <arcpath id="021" x="6085.0" y="272.0" curvePoint="false"/>
 <arcpath id="022" x="5762.0" y="216.0" curvePoint="false"/>
 <arcpath id="023" x="5756.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_GKHasBall" source="BallLeavesPenaltyArea" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5559.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="5565.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="6465.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="6465.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="6465.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="6465.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="6465.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="6465.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="6465.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="6465.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="6465.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="6465.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="6465.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="6465.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="6465.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="6465.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="6465.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="6465.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="6465.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="6465.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="6465.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="6465.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="6465.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="6465.0" y="2636.0" curvePoint="false"/>
 <arcpath id="024" x="5504.0" y="2692.0" curvePoint="false"/>
 <arcpath id="025" x="5504.0" y="2746.0" curvePoint="false"/>
 <arcpath id="026" x="4565.0" y="2802.0" curvePoint="false"/>
 <arcpath id="027" x="4565.0" y="2856.0" curvePoint="false"/>
 <arcpath id="028" x="2734.0" y="2912.0" curvePoint="false"/>
 <arcpath id="029" x="2734.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5559.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="5553.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="5386.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="5383.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5559.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="5559.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="6365.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="6365.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="6365.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="6365.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="6365.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="6365.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="6365.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="6365.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="6365.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="6365.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="6365.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="6365.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="6365.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="6365.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="6365.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="6365.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="6365.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="6365.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="6365.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="6365.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="4943.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="4946.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5181.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="5175.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6245.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6245.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="6245.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="6245.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="6245.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="6245.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="6245.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="6245.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="6245.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="6245.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="6245.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="6245.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="6245.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="6245.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="6245.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="6245.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="6245.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="6245.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="6245.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="6245.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="6245.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="6245.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="6425.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="6425.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="6425.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="6425.0" y="1152.0" curvePoint="false"/>
 <arcpath id="028" x="6425.0" y="1096.0" curvePoint="false"/>
 <arcpath id="029" x="6425.0" y="1042.0" curvePoint="false"/>
 <arcpath id="030" x="6425.0" y="986.0" curvePoint="false"/>
 <arcpath id="031" x="6425.0" y="932.0" curvePoint="false"/>
 <arcpath id="032" x="6425.0" y="876.0" curvePoint="false"/>
 <arcpath id="033" x="6425.0" y="822.0" curvePoint="false"/>
 <arcpath id="034" x="6425.0" y="766.0" curvePoint="false"/>
 <arcpath id="035" x="6425.0" y="712.0" curvePoint="false"/>
 <arcpath id="036" x="6425.0" y="656.0" curvePoint="false"/>
 <arcpath id="037" x="6425.0" y="602.0" curvePoint="false"/>
 <arcpath id="038" x="6425.0" y="546.0" curvePoint="false"/>
 <arcpath id="039" x="6425.0" y="492.0" curvePoint="false"/>
 <arcpath id="040" x="6425.0" y="436.0" curvePoint="false"/>
 <arcpath id="041" x="6425.0" y="382.0" curvePoint="false"/>
 <arcpath id="042" x="6443.0" y="326.0" curvePoint="false"/>
 <arcpath id="043" x="6443.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5603.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5610.2" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="6440.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="6443.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6443.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="6443.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="6425.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="6425.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="6425.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="6425.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="6425.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="6425.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="6425.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="6425.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="6425.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="6425.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="6425.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="6425.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="6425.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="6425.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="6425.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="6425.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="6425.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="6425.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="6245.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="6245.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="6245.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="6245.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="6245.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="6245.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="6245.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="6245.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="6245.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="6245.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="6245.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="6245.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="6245.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="6245.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="6245.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="6245.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="6245.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="6245.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="6245.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="6245.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="6245.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="6245.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="5175.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="5181.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6443.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="6446.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="5768.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="5756.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentRecoversBall" source="NOT_GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2734.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2732.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="4485.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="4485.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="4999.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="4999.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5181.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="5181.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4996.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4999.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_GKHasBall" source="OpponentRecoversBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4999.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4999.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="4485.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="4485.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="2732.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="2734.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4999.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5002.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="5309.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="5306.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to CaughtBallStops" source="GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2623.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2611.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="1145.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="1145.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="1145.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="1145.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="1145.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="1145.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="1145.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="1145.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="1145.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="1145.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="1145.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="1145.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="1145.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="1145.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="1145.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="1145.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="565.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="565.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="565.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="565.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="565.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="565.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="565.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="565.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="565.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="565.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="565.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="565.0" y="1372.0" curvePoint="false"/>
 <arcpath id="030" x="565.0" y="1316.0" curvePoint="false"/>
 <arcpath id="031" x="565.0" y="1262.0" curvePoint="false"/>
 <arcpath id="032" x="565.0" y="1206.0" curvePoint="false"/>
 <arcpath id="033" x="565.0" y="1152.0" curvePoint="false"/>
 <arcpath id="034" x="565.0" y="1096.0" curvePoint="false"/>
 <arcpath id="035" x="565.0" y="1042.0" curvePoint="false"/>
 <arcpath id="036" x="325.0" y="986.0" curvePoint="false"/>
 <arcpath id="037" x="325.0" y="932.0" curvePoint="false"/>
 <arcpath id="038" x="325.0" y="876.0" curvePoint="false"/>
 <arcpath id="039" x="325.0" y="822.0" curvePoint="false"/>
 <arcpath id="040" x="325.0" y="766.0" curvePoint="false"/>
 <arcpath id="041" x="325.0" y="712.0" curvePoint="false"/>
 <arcpath id="042" x="325.0" y="656.0" curvePoint="false"/>
 <arcpath id="043" x="325.0" y="602.0" curvePoint="false"/>
 <arcpath id="044" x="145.0" y="546.0" curvePoint="false"/>
 <arcpath id="045" x="145.0" y="492.0" curvePoint="false"/>
 <arcpath id="046" x="145.0" y="436.0" curvePoint="false"/>
 <arcpath id="047" x="145.0" y="382.0" curvePoint="false"/>
 <arcpath id="048" x="83.0" y="326.0" curvePoint="false"/>
 <arcpath id="049" x="83.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to CaughtBallStops" source="BallMoving2Goal" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5603.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5591.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="80.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to GKHasBall" source="CaughtBallStops" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="145.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="145.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="145.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="145.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="325.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="325.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="325.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="325.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="325.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="325.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="325.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="325.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="565.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="565.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="565.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="565.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="565.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="565.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="565.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="565.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="565.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="565.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="565.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="565.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="565.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="565.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="565.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="565.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="565.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="565.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="1145.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="1145.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="1145.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="1145.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="1145.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="1145.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="1145.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="1145.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="1145.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="1145.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="1145.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="1145.0" y="2636.0" curvePoint="false"/>
 <arcpath id="044" x="1145.0" y="2692.0" curvePoint="false"/>
 <arcpath id="045" x="1145.0" y="2746.0" curvePoint="false"/>
 <arcpath id="046" x="1145.0" y="2802.0" curvePoint="false"/>
 <arcpath id="047" x="1145.0" y="2856.0" curvePoint="false"/>
 <arcpath id="048" x="2611.0" y="2912.0" curvePoint="false"/>
 <arcpath id="049" x="2623.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="86.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="5744.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="5756.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3961.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3973.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="5891.6" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="5894.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4779.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4791.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="5906.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="5894.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3780.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3789.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="5886.8" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="5894.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4253.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4256.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="5896.4" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="5894.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5894.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5891.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3973.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3961.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5894.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5906.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4791.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4779.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5894.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5882.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3636.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3627.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5894.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5901.2" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4360.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4357.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3961.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3962.714285714286" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4289.2" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4282.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4779.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4776.6" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4294.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4282.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3780.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3783.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4284.4" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4282.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKInCloseGoal" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3043.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3046.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4270.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4282.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4282.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4289.2" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3962.714285714286" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3961.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4282.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4294.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4776.6" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4779.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4282.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4279.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3630.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3627.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to NOT_GKInCloseGoal" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4282.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4274.8" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3185.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3182.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3961.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3949.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2130.2" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2123.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4779.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4767.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2135.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2123.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3780.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3771.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2125.4" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2123.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3349.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3346.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2111.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2123.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2123.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2130.2" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3949.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3961.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2123.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2135.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4767.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4779.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2123.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2120.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3618.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3627.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2123.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2115.8" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3471.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3474.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3961.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3952.4285714285716" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2474.4" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2472.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4603.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="4591.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="4591.0" y="1320.0" curvePoint="false"/>
 <arcpath id="003" x="645.0" y="1320.0" curvePoint="false"/>
 <arcpath id="004" x="645.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="645.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="645.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="645.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="645.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="645.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="645.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="645.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="645.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="645.0" y="1866.0" curvePoint="false"/>
 <arcpath id="014" x="645.0" y="1922.0" curvePoint="false"/>
 <arcpath id="015" x="645.0" y="1976.0" curvePoint="false"/>
 <arcpath id="016" x="1245.0" y="2032.0" curvePoint="false"/>
 <arcpath id="017" x="1245.0" y="2086.0" curvePoint="false"/>
 <arcpath id="018" x="1245.0" y="2142.0" curvePoint="false"/>
 <arcpath id="019" x="1245.0" y="2196.0" curvePoint="false"/>
 <arcpath id="020" x="1245.0" y="2252.0" curvePoint="false"/>
 <arcpath id="021" x="1245.0" y="2306.0" curvePoint="false"/>
 <arcpath id="022" x="1245.0" y="2362.0" curvePoint="false"/>
 <arcpath id="023" x="1245.0" y="2416.0" curvePoint="false"/>
 <arcpath id="024" x="1245.0" y="2472.0" curvePoint="false"/>
 <arcpath id="025" x="1245.0" y="2526.0" curvePoint="false"/>
 <arcpath id="026" x="1245.0" y="2582.0" curvePoint="false"/>
 <arcpath id="027" x="1245.0" y="2636.0" curvePoint="false"/>
 <arcpath id="028" x="2460.0" y="2692.0" curvePoint="false"/>
 <arcpath id="029" x="2472.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3182.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3173.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2469.6" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2472.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4253.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4250.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2479.2" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2472.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2472.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2474.4" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3952.4285714285716" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3961.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2472.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2460.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="1245.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="1245.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="1245.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="1245.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="1245.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="1245.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="1245.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="1245.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="1245.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="1245.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="1245.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="1245.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="645.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="645.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="645.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="645.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="645.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="645.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="645.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="645.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="645.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="645.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="645.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="645.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="645.0" y="1320.0" curvePoint="false"/>
 <arcpath id="027" x="4591.0" y="1320.0" curvePoint="false"/>
 <arcpath id="028" x="4591.0" y="1316.0" curvePoint="false"/>
 <arcpath id="029" x="4603.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2472.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2464.8" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3034.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3043.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2472.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2484.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4354.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4357.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3961.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3955.8571428571427" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2798.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2786.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4603.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="4595.8" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="4595.8" y="1324.0" curvePoint="false"/>
 <arcpath id="003" x="685.0" y="1324.0" curvePoint="false"/>
 <arcpath id="004" x="685.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="685.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="685.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="685.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="685.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="685.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="685.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="685.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="685.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="685.0" y="1866.0" curvePoint="false"/>
 <arcpath id="014" x="685.0" y="1922.0" curvePoint="false"/>
 <arcpath id="015" x="685.0" y="1976.0" curvePoint="false"/>
 <arcpath id="016" x="1285.0" y="2032.0" curvePoint="false"/>
 <arcpath id="017" x="1285.0" y="2086.0" curvePoint="false"/>
 <arcpath id="018" x="1285.0" y="2142.0" curvePoint="false"/>
 <arcpath id="019" x="1285.0" y="2196.0" curvePoint="false"/>
 <arcpath id="020" x="1285.0" y="2252.0" curvePoint="false"/>
 <arcpath id="021" x="1285.0" y="2306.0" curvePoint="false"/>
 <arcpath id="022" x="1285.0" y="2362.0" curvePoint="false"/>
 <arcpath id="023" x="1285.0" y="2416.0" curvePoint="false"/>
 <arcpath id="024" x="1285.0" y="2472.0" curvePoint="false"/>
 <arcpath id="025" x="1285.0" y="2526.0" curvePoint="false"/>
 <arcpath id="026" x="1285.0" y="2582.0" curvePoint="false"/>
 <arcpath id="027" x="1285.0" y="2636.0" curvePoint="false"/>
 <arcpath id="028" x="2774.0" y="2692.0" curvePoint="false"/>
 <arcpath id="029" x="2786.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3182.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3179.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2783.6" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2786.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3627.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3624.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2788.4" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2786.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2786.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2798.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3955.8571428571427" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3961.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2786.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2774.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="1285.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="1285.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="1285.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="1285.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="1285.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="1285.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="1285.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="1285.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="1285.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="1285.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="1285.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="1285.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="685.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="685.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="685.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="685.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="685.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="685.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="685.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="685.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="685.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="685.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="685.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="685.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="685.0" y="1324.0" curvePoint="false"/>
 <arcpath id="027" x="4595.8" y="1324.0" curvePoint="false"/>
 <arcpath id="028" x="4595.8" y="1316.0" curvePoint="false"/>
 <arcpath id="029" x="4603.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2786.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2778.8" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3040.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3043.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2786.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2793.2" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3777.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3780.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3961.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3969.5714285714284" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="5194.2" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="5187.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4603.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="4610.2" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="6285.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="6285.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="6285.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="6285.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="6285.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="6285.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="6285.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="6285.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="6285.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="6285.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="6285.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="6285.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="6285.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="6285.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="6285.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="6285.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="6285.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="6285.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="6285.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="6285.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="6285.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="6285.0" y="2526.0" curvePoint="false"/>
 <arcpath id="024" x="5441.0" y="2582.0" curvePoint="false"/>
 <arcpath id="025" x="5441.0" y="2636.0" curvePoint="false"/>
 <arcpath id="026" x="5199.0" y="2692.0" curvePoint="false"/>
 <arcpath id="027" x="5187.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3182.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3191.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="5179.8" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="5187.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3349.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3352.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="5184.6" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="5187.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5187.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5194.2" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3969.5714285714284" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3961.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5187.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5199.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="5441.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="5441.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="6285.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="6285.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="6285.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="6285.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="6285.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="6285.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="6285.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="6285.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="6285.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="6285.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="6285.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="6285.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="6285.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="6285.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="6285.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="6285.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="6285.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="6285.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="6285.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="6285.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="6285.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="6285.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="4610.2" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="4603.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5187.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5175.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3052.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3043.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5187.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5189.4" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3477.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3474.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to GKLeavesPosition" source="NOT_GKInGoal" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4357.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4348.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="3345.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="3345.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="3265.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="3265.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="3425.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="3425.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="3443.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="3443.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to GKLeavesPosition" source="GKInPosition" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3163.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3169.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="3440.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="3443.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInGoal" source="GKLeavesPosition" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3443.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="3443.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="3425.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="3425.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="3265.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="3265.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="3345.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="3345.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="4348.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="4357.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInPosition" source="GKLeavesPosition" target="NOT_GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3443.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="3446.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="3295.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="3295.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallMovesAwayFromGK" source="NOT_GKHasBall" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2734.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2726.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="4265.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="4265.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="4655.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="4655.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallMovesAwayFromGK" source="NOT_BallStopped" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5306.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="5303.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4661.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4655.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallMovesAwayFromGK" source="GKClose2Ball" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3961.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3966.1428571428573" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4649.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4655.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKHasBall" source="BallMovesAwayFromGK" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4655.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4655.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="4265.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="4265.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="2726.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="2734.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_BallStopped" source="BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4655.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4661.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="5303.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="5306.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKClose2Ball" source="BallMovesAwayFromGK" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4655.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4655.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4102.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4093.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to GKStartsMoving" source="BallMoving2Goal" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5603.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5595.8" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2923.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2923.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStopped to GKStartsMoving" source="GKStopped" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="243.0" y="5135.0" curvePoint="false"/>
 <arcpath id="001" x="237.0" y="5112.0" curvePoint="false"/>
 <arcpath id="002" x="225.0" y="5056.0" curvePoint="false"/>
 <arcpath id="003" x="225.0" y="5002.0" curvePoint="false"/>
 <arcpath id="004" x="265.0" y="4946.0" curvePoint="false"/>
 <arcpath id="005" x="265.0" y="4892.0" curvePoint="false"/>
 <arcpath id="006" x="265.0" y="4836.0" curvePoint="false"/>
 <arcpath id="007" x="265.0" y="4782.0" curvePoint="false"/>
 <arcpath id="008" x="265.0" y="4726.0" curvePoint="false"/>
 <arcpath id="009" x="265.0" y="4672.0" curvePoint="false"/>
 <arcpath id="010" x="265.0" y="4616.0" curvePoint="false"/>
 <arcpath id="011" x="265.0" y="4562.0" curvePoint="false"/>
 <arcpath id="012" x="265.0" y="4506.0" curvePoint="false"/>
 <arcpath id="013" x="265.0" y="4452.0" curvePoint="false"/>
 <arcpath id="014" x="265.0" y="4396.0" curvePoint="false"/>
 <arcpath id="015" x="265.0" y="4342.0" curvePoint="false"/>
 <arcpath id="016" x="85.0" y="4286.0" curvePoint="false"/>
 <arcpath id="017" x="85.0" y="4232.0" curvePoint="false"/>
 <arcpath id="018" x="85.0" y="4176.0" curvePoint="false"/>
 <arcpath id="019" x="85.0" y="4122.0" curvePoint="false"/>
 <arcpath id="020" x="85.0" y="4066.0" curvePoint="false"/>
 <arcpath id="021" x="85.0" y="4012.0" curvePoint="false"/>
 <arcpath id="022" x="85.0" y="3956.0" curvePoint="false"/>
 <arcpath id="023" x="85.0" y="3902.0" curvePoint="false"/>
 <arcpath id="024" x="85.0" y="3846.0" curvePoint="false"/>
 <arcpath id="025" x="85.0" y="3792.0" curvePoint="false"/>
 <arcpath id="026" x="85.0" y="3736.0" curvePoint="false"/>
 <arcpath id="027" x="85.0" y="3682.0" curvePoint="false"/>
 <arcpath id="028" x="85.0" y="3626.0" curvePoint="false"/>
 <arcpath id="029" x="85.0" y="3572.0" curvePoint="false"/>
 <arcpath id="030" x="85.0" y="3516.0" curvePoint="false"/>
 <arcpath id="031" x="85.0" y="3462.0" curvePoint="false"/>
 <arcpath id="032" x="85.0" y="3406.0" curvePoint="false"/>
 <arcpath id="033" x="85.0" y="3352.0" curvePoint="false"/>
 <arcpath id="034" x="85.0" y="3296.0" curvePoint="false"/>
 <arcpath id="035" x="85.0" y="3242.0" curvePoint="false"/>
 <arcpath id="036" x="85.0" y="3186.0" curvePoint="false"/>
 <arcpath id="037" x="85.0" y="3132.0" curvePoint="false"/>
 <arcpath id="038" x="85.0" y="3076.0" curvePoint="false"/>
 <arcpath id="039" x="85.0" y="3022.0" curvePoint="false"/>
 <arcpath id="040" x="85.0" y="2966.0" curvePoint="false"/>
 <arcpath id="041" x="85.0" y="2912.0" curvePoint="false"/>
 <arcpath id="042" x="85.0" y="2856.0" curvePoint="false"/>
 <arcpath id="043" x="85.0" y="2802.0" curvePoint="false"/>
 <arcpath id="044" x="85.0" y="2746.0" curvePoint="false"/>
 <arcpath id="045" x="85.0" y="2692.0" curvePoint="false"/>
 <arcpath id="046" x="85.0" y="2636.0" curvePoint="false"/>
 <arcpath id="047" x="85.0" y="2582.0" curvePoint="false"/>
 <arcpath id="048" x="85.0" y="2526.0" curvePoint="false"/>
 <arcpath id="049" x="85.0" y="2472.0" curvePoint="false"/>
 <arcpath id="050" x="85.0" y="2416.0" curvePoint="false"/>
 <arcpath id="051" x="85.0" y="2362.0" curvePoint="false"/>
 <arcpath id="052" x="85.0" y="2306.0" curvePoint="false"/>
 <arcpath id="053" x="85.0" y="2252.0" curvePoint="false"/>
 <arcpath id="054" x="85.0" y="2196.0" curvePoint="false"/>
 <arcpath id="055" x="85.0" y="2142.0" curvePoint="false"/>
 <arcpath id="056" x="85.0" y="2086.0" curvePoint="false"/>
 <arcpath id="057" x="85.0" y="2032.0" curvePoint="false"/>
 <arcpath id="058" x="85.0" y="1976.0" curvePoint="false"/>
 <arcpath id="059" x="85.0" y="1922.0" curvePoint="false"/>
 <arcpath id="060" x="85.0" y="1866.0" curvePoint="false"/>
 <arcpath id="061" x="85.0" y="1812.0" curvePoint="false"/>
 <arcpath id="062" x="85.0" y="1756.0" curvePoint="false"/>
 <arcpath id="063" x="85.0" y="1702.0" curvePoint="false"/>
 <arcpath id="064" x="85.0" y="1646.0" curvePoint="false"/>
 <arcpath id="065" x="85.0" y="1592.0" curvePoint="false"/>
 <arcpath id="066" x="85.0" y="1536.0" curvePoint="false"/>
 <arcpath id="067" x="85.0" y="1482.0" curvePoint="false"/>
 <arcpath id="068" x="85.0" y="1426.0" curvePoint="false"/>
 <arcpath id="069" x="85.0" y="1372.0" curvePoint="false"/>
 <arcpath id="070" x="85.0" y="1316.0" curvePoint="false"/>
 <arcpath id="071" x="85.0" y="1262.0" curvePoint="false"/>
 <arcpath id="072" x="85.0" y="1206.0" curvePoint="false"/>
 <arcpath id="073" x="85.0" y="1152.0" curvePoint="false"/>
 <arcpath id="074" x="85.0" y="1096.0" curvePoint="false"/>
 <arcpath id="075" x="85.0" y="1042.0" curvePoint="false"/>
 <arcpath id="076" x="85.0" y="986.0" curvePoint="false"/>
 <arcpath id="077" x="85.0" y="932.0" curvePoint="false"/>
 <arcpath id="078" x="85.0" y="876.0" curvePoint="false"/>
 <arcpath id="079" x="85.0" y="822.0" curvePoint="false"/>
 <arcpath id="080" x="85.0" y="766.0" curvePoint="false"/>
 <arcpath id="081" x="85.0" y="712.0" curvePoint="false"/>
 <arcpath id="082" x="85.0" y="656.0" curvePoint="false"/>
 <arcpath id="083" x="85.0" y="602.0" curvePoint="false"/>
 <arcpath id="084" x="85.0" y="546.0" curvePoint="false"/>
 <arcpath id="085" x="85.0" y="492.0" curvePoint="false"/>
 <arcpath id="086" x="85.0" y="436.0" curvePoint="false"/>
 <arcpath id="087" x="85.0" y="382.0" curvePoint="false"/>
 <arcpath id="088" x="2920.0" y="326.0" curvePoint="false"/>
 <arcpath id="089" x="2923.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to BallMoving2Goal" source="GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2923.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2923.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="5595.8" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="5603.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to NOT_GKStopped" source="GKStartsMoving" target="NOT_GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2923.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2926.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="3045.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="3045.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="3045.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="3045.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="405.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="405.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="405.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="405.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="405.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="405.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="405.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="405.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="725.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="725.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="725.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="725.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="725.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="725.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="725.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="725.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="725.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="725.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="725.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="725.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="725.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="725.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="725.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="725.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="725.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="725.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="1325.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="1325.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="1325.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="1325.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="1325.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="1325.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="1325.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="1325.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="1325.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="1325.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="1325.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="1325.0" y="2636.0" curvePoint="false"/>
 <arcpath id="044" x="3131.0" y="2692.0" curvePoint="false"/>
 <arcpath id="045" x="3131.0" y="2746.0" curvePoint="false"/>
 <arcpath id="046" x="2365.0" y="2802.0" curvePoint="false"/>
 <arcpath id="047" x="2365.0" y="2856.0" curvePoint="false"/>
 <arcpath id="048" x="2855.0" y="2912.0" curvePoint="false"/>
 <arcpath id="049" x="2855.0" y="2966.0" curvePoint="false"/>
 <arcpath id="050" x="2565.0" y="3022.0" curvePoint="false"/>
 <arcpath id="051" x="2565.0" y="3076.0" curvePoint="false"/>
 <arcpath id="052" x="2565.0" y="3132.0" curvePoint="false"/>
 <arcpath id="053" x="2565.0" y="3186.0" curvePoint="false"/>
 <arcpath id="054" x="2565.0" y="3242.0" curvePoint="false"/>
 <arcpath id="055" x="2565.0" y="3296.0" curvePoint="false"/>
 <arcpath id="056" x="2565.0" y="3352.0" curvePoint="false"/>
 <arcpath id="057" x="2565.0" y="3406.0" curvePoint="false"/>
 <arcpath id="058" x="2565.0" y="3462.0" curvePoint="false"/>
 <arcpath id="059" x="2565.0" y="3516.0" curvePoint="false"/>
 <arcpath id="060" x="2845.0" y="3572.0" curvePoint="false"/>
 <arcpath id="061" x="2845.0" y="3626.0" curvePoint="false"/>
 <arcpath id="062" x="2845.0" y="3682.0" curvePoint="false"/>
 <arcpath id="063" x="2845.0" y="3736.0" curvePoint="false"/>
 <arcpath id="064" x="2845.0" y="3792.0" curvePoint="false"/>
 <arcpath id="065" x="2845.0" y="3846.0" curvePoint="false"/>
 <arcpath id="066" x="2845.0" y="3902.0" curvePoint="false"/>
 <arcpath id="067" x="2845.0" y="3956.0" curvePoint="false"/>
 <arcpath id="068" x="2845.0" y="4012.0" curvePoint="false"/>
 <arcpath id="069" x="2845.0" y="4066.0" curvePoint="false"/>
 <arcpath id="070" x="2845.0" y="4122.0" curvePoint="false"/>
 <arcpath id="071" x="2845.0" y="4176.0" curvePoint="false"/>
 <arcpath id="072" x="2845.0" y="4232.0" curvePoint="false"/>
 <arcpath id="073" x="2845.0" y="4286.0" curvePoint="false"/>
 <arcpath id="074" x="2685.0" y="4342.0" curvePoint="false"/>
 <arcpath id="075" x="2685.0" y="4396.0" curvePoint="false"/>
 <arcpath id="076" x="2685.0" y="4452.0" curvePoint="false"/>
 <arcpath id="077" x="2685.0" y="4506.0" curvePoint="false"/>
 <arcpath id="078" x="2685.0" y="4562.0" curvePoint="false"/>
 <arcpath id="079" x="2685.0" y="4616.0" curvePoint="false"/>
 <arcpath id="080" x="2685.0" y="4672.0" curvePoint="false"/>
 <arcpath id="081" x="2685.0" y="4726.0" curvePoint="false"/>
 <arcpath id="082" x="2685.0" y="4782.0" curvePoint="false"/>
 <arcpath id="083" x="2685.0" y="4836.0" curvePoint="false"/>
 <arcpath id="084" x="2685.0" y="4892.0" curvePoint="false"/>
 <arcpath id="085" x="2685.0" y="4946.0" curvePoint="false"/>
 <arcpath id="086" x="2685.0" y="5002.0" curvePoint="false"/>
 <arcpath id="087" x="2685.0" y="5056.0" curvePoint="false"/>
 <arcpath id="088" x="351.0" y="5112.0" curvePoint="false"/>
 <arcpath id="089" x="354.0" y="5135.0" curvePoint="false"/>
</arc>
<arc id="GameStart to GameEnds" source="GameStart" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3283.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3283.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3323.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3323.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GameOver to GameEnds" source="NOT_GameOver" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3047.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="3044.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="3065.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="3065.0" y="4232.0" curvePoint="false"/>
 <arcpath id="004" x="3065.0" y="4176.0" curvePoint="false"/>
 <arcpath id="005" x="3065.0" y="4122.0" curvePoint="false"/>
 <arcpath id="006" x="3065.0" y="4066.0" curvePoint="false"/>
 <arcpath id="007" x="3065.0" y="4012.0" curvePoint="false"/>
 <arcpath id="008" x="3065.0" y="3956.0" curvePoint="false"/>
 <arcpath id="009" x="3065.0" y="3902.0" curvePoint="false"/>
 <arcpath id="010" x="3065.0" y="3846.0" curvePoint="false"/>
 <arcpath id="011" x="3065.0" y="3792.0" curvePoint="false"/>
 <arcpath id="012" x="3065.0" y="3736.0" curvePoint="false"/>
 <arcpath id="013" x="3065.0" y="3682.0" curvePoint="false"/>
 <arcpath id="014" x="3065.0" y="3626.0" curvePoint="false"/>
 <arcpath id="015" x="3065.0" y="3572.0" curvePoint="false"/>
 <arcpath id="016" x="3365.0" y="3516.0" curvePoint="false"/>
 <arcpath id="017" x="3365.0" y="3462.0" curvePoint="false"/>
 <arcpath id="018" x="3365.0" y="3406.0" curvePoint="false"/>
 <arcpath id="019" x="3365.0" y="3352.0" curvePoint="false"/>
 <arcpath id="020" x="3365.0" y="3296.0" curvePoint="false"/>
 <arcpath id="021" x="3365.0" y="3242.0" curvePoint="false"/>
 <arcpath id="022" x="3365.0" y="3186.0" curvePoint="false"/>
 <arcpath id="023" x="3365.0" y="3132.0" curvePoint="false"/>
 <arcpath id="024" x="3565.0" y="3076.0" curvePoint="false"/>
 <arcpath id="025" x="3565.0" y="3022.0" curvePoint="false"/>
 <arcpath id="026" x="3565.0" y="2966.0" curvePoint="false"/>
 <arcpath id="027" x="3565.0" y="2912.0" curvePoint="false"/>
 <arcpath id="028" x="3985.0" y="2856.0" curvePoint="false"/>
 <arcpath id="029" x="3985.0" y="2802.0" curvePoint="false"/>
 <arcpath id="030" x="4098.0" y="2746.0" curvePoint="false"/>
 <arcpath id="031" x="4098.0" y="2692.0" curvePoint="false"/>
 <arcpath id="032" x="4098.0" y="2640.0" curvePoint="false"/>
 <arcpath id="033" x="4721.0" y="2640.0" curvePoint="false"/>
 <arcpath id="034" x="4721.0" y="2636.0" curvePoint="false"/>
 <arcpath id="035" x="4721.0" y="2582.0" curvePoint="false"/>
 <arcpath id="036" x="3785.0" y="2526.0" curvePoint="false"/>
 <arcpath id="037" x="3785.0" y="2472.0" curvePoint="false"/>
 <arcpath id="038" x="3785.0" y="2416.0" curvePoint="false"/>
 <arcpath id="039" x="3785.0" y="2362.0" curvePoint="false"/>
 <arcpath id="040" x="3785.0" y="2306.0" curvePoint="false"/>
 <arcpath id="041" x="3785.0" y="2252.0" curvePoint="false"/>
 <arcpath id="042" x="3785.0" y="2196.0" curvePoint="false"/>
 <arcpath id="043" x="3785.0" y="2142.0" curvePoint="false"/>
 <arcpath id="044" x="3785.0" y="2086.0" curvePoint="false"/>
 <arcpath id="045" x="3785.0" y="2032.0" curvePoint="false"/>
 <arcpath id="046" x="3785.0" y="1976.0" curvePoint="false"/>
 <arcpath id="047" x="3785.0" y="1922.0" curvePoint="false"/>
 <arcpath id="048" x="2545.0" y="1866.0" curvePoint="false"/>
 <arcpath id="049" x="2545.0" y="1812.0" curvePoint="false"/>
 <arcpath id="050" x="3105.0" y="1756.0" curvePoint="false"/>
 <arcpath id="051" x="3105.0" y="1702.0" curvePoint="false"/>
 <arcpath id="052" x="3105.0" y="1646.0" curvePoint="false"/>
 <arcpath id="053" x="3105.0" y="1592.0" curvePoint="false"/>
 <arcpath id="054" x="3105.0" y="1536.0" curvePoint="false"/>
 <arcpath id="055" x="3105.0" y="1482.0" curvePoint="false"/>
 <arcpath id="056" x="3305.0" y="1426.0" curvePoint="false"/>
 <arcpath id="057" x="3305.0" y="1372.0" curvePoint="false"/>
 <arcpath id="058" x="2985.0" y="1316.0" curvePoint="false"/>
 <arcpath id="059" x="2985.0" y="1262.0" curvePoint="false"/>
 <arcpath id="060" x="2985.0" y="1206.0" curvePoint="false"/>
 <arcpath id="061" x="2985.0" y="1152.0" curvePoint="false"/>
 <arcpath id="062" x="2925.0" y="1096.0" curvePoint="false"/>
 <arcpath id="063" x="2925.0" y="1042.0" curvePoint="false"/>
 <arcpath id="064" x="3225.0" y="986.0" curvePoint="false"/>
 <arcpath id="065" x="3225.0" y="932.0" curvePoint="false"/>
 <arcpath id="066" x="3225.0" y="876.0" curvePoint="false"/>
 <arcpath id="067" x="3225.0" y="822.0" curvePoint="false"/>
 <arcpath id="068" x="3025.0" y="766.0" curvePoint="false"/>
 <arcpath id="069" x="3025.0" y="712.0" curvePoint="false"/>
 <arcpath id="070" x="3205.0" y="656.0" curvePoint="false"/>
 <arcpath id="071" x="3205.0" y="602.0" curvePoint="false"/>
 <arcpath id="072" x="3205.0" y="546.0" curvePoint="false"/>
 <arcpath id="073" x="3205.0" y="492.0" curvePoint="false"/>
 <arcpath id="074" x="3205.0" y="436.0" curvePoint="false"/>
 <arcpath id="075" x="3205.0" y="382.0" curvePoint="false"/>
 <arcpath id="076" x="3320.0" y="326.0" curvePoint="false"/>
 <arcpath id="077" x="3323.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameStart" source="GameEnds" target="GameStart"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3323.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3323.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3283.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3283.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameOver" source="GameEnds" target="GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3323.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3326.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="3245.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="3245.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="3245.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="3245.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="3245.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="3245.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="3065.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="3065.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="3265.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="3265.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="3265.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="3265.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="2965.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="2965.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="3025.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="3025.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="3025.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="3025.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="3345.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="3345.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="3145.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="3145.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="3145.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="3145.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="3145.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="3145.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="4005.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="4005.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="3825.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="3825.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="3825.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="3825.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="3825.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="3825.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="3825.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="3825.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="3825.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="3825.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="3825.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="3825.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="4731.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="4731.0" y="2636.0" curvePoint="false"/>
 <arcpath id="044" x="4731.0" y="2644.0" curvePoint="false"/>
 <arcpath id="045" x="4108.0" y="2644.0" curvePoint="false"/>
 <arcpath id="046" x="4108.0" y="2692.0" curvePoint="false"/>
 <arcpath id="047" x="4108.0" y="2746.0" curvePoint="false"/>
 <arcpath id="048" x="4025.0" y="2802.0" curvePoint="false"/>
 <arcpath id="049" x="4025.0" y="2856.0" curvePoint="false"/>
 <arcpath id="050" x="3605.0" y="2912.0" curvePoint="false"/>
 <arcpath id="051" x="3605.0" y="2966.0" curvePoint="false"/>
 <arcpath id="052" x="3605.0" y="3022.0" curvePoint="false"/>
 <arcpath id="053" x="3605.0" y="3076.0" curvePoint="false"/>
 <arcpath id="054" x="3405.0" y="3132.0" curvePoint="false"/>
 <arcpath id="055" x="3405.0" y="3186.0" curvePoint="false"/>
 <arcpath id="056" x="3405.0" y="3242.0" curvePoint="false"/>
 <arcpath id="057" x="3405.0" y="3296.0" curvePoint="false"/>
 <arcpath id="058" x="3405.0" y="3352.0" curvePoint="false"/>
 <arcpath id="059" x="3405.0" y="3406.0" curvePoint="false"/>
 <arcpath id="060" x="3405.0" y="3462.0" curvePoint="false"/>
 <arcpath id="061" x="3405.0" y="3516.0" curvePoint="false"/>
 <arcpath id="062" x="3105.0" y="3572.0" curvePoint="false"/>
 <arcpath id="063" x="3105.0" y="3626.0" curvePoint="false"/>
 <arcpath id="064" x="3105.0" y="3682.0" curvePoint="false"/>
 <arcpath id="065" x="3105.0" y="3736.0" curvePoint="false"/>
 <arcpath id="066" x="3105.0" y="3792.0" curvePoint="false"/>
 <arcpath id="067" x="3105.0" y="3846.0" curvePoint="false"/>
 <arcpath id="068" x="3105.0" y="3902.0" curvePoint="false"/>
 <arcpath id="069" x="3105.0" y="3956.0" curvePoint="false"/>
 <arcpath id="070" x="3105.0" y="4012.0" curvePoint="false"/>
 <arcpath id="071" x="3105.0" y="4066.0" curvePoint="false"/>
 <arcpath id="072" x="3105.0" y="4122.0" curvePoint="false"/>
 <arcpath id="073" x="3105.0" y="4176.0" curvePoint="false"/>
 <arcpath id="074" x="3105.0" y="4232.0" curvePoint="false"/>
 <arcpath id="075" x="3105.0" y="4286.0" curvePoint="false"/>
 <arcpath id="076" x="2940.0" y="4342.0" curvePoint="false"/>
 <arcpath id="077" x="2943.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to GKLosesSightOfBall" source="NOT_GKHasBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2734.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2736.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="4605.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="4605.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="5532.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="5532.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GKLosesSightOfBall" source="GKSeeBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4489.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4498.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="5529.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="5532.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKHasBall" source="GKLosesSightOfBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5532.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5532.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="4605.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="4605.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="2736.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="2734.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKSeeBall" source="GKLosesSightOfBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5532.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5535.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4603.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4600.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKSeeBall to GKSeesBallAgain" source="NOT_GKSeeBall" target="GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4600.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4597.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3966.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3963.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKSeesBallAgain to GKSeeBall" source="GKSeesBallAgain" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3963.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="3960.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4492.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4489.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.GKClose2Ball" source="action.CloseTheShotAngle" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16078.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="16072.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="10531.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="10531.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.GKClose2Ball" source="GKSeeBall" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4489.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4487.285714285715" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="10537.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="10531.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to CloseTheShotAngle.GKClose2Ball" source="NOT_GKClose2Ball" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4093.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4093.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="10531.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="10531.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to action.CloseTheShotAngle" source="CloseTheShotAngle.GKClose2Ball" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10531.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="10531.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="16072.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="16078.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKSeeBall" source="CloseTheShotAngle.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10531.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="10537.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4487.285714285715" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4489.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKClose2Ball" source="CloseTheShotAngle.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10531.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="10525.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="3955.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="3961.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.BallStopped" source="action.CloseTheShotAngle" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16078.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="16078.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="11853.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="11853.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.BallStopped" source="GKSeeBall" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4489.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4494.142857142857" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="11847.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="11853.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to CloseTheShotAngle.BallStopped" source="NOT_BallStopped" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5306.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="5306.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="11859.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="11853.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to action.CloseTheShotAngle" source="CloseTheShotAngle.BallStopped" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11853.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="11853.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="16078.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="16078.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to GKSeeBall" source="CloseTheShotAngle.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11853.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="11847.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4494.142857142857" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4489.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to BallStopped" source="CloseTheShotAngle.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11853.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="11853.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="5181.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="5181.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to KickBall.NOT_GKHasBall" source="action.KickBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15785.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="15779.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="9877.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="9874.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to KickBall.NOT_GKHasBall" source="GKSeeBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4489.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4486.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3365.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3365.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="9871.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="9874.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to KickBall.NOT_GKHasBall" source="GKHasBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2623.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2620.6" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="2620.6" y="2868.0" curvePoint="false"/>
 <arcpath id="003" x="9871.0" y="2868.0" curvePoint="false"/>
 <arcpath id="004" x="9871.0" y="2856.0" curvePoint="false"/>
 <arcpath id="005" x="9874.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to action.KickBall" source="KickBall.NOT_GKHasBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9874.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="9877.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="15779.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="15785.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to GKSeeBall" source="KickBall.NOT_GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9874.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="9871.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="3365.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="3365.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="4486.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="4489.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to NOT_GKHasBall" source="KickBall.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9874.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="9877.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="9877.0" y="2872.0" curvePoint="false"/>
 <arcpath id="003" x="2742.0" y="2872.0" curvePoint="false"/>
 <arcpath id="004" x="2742.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="2734.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to CatchBall.GKHasBall" source="action.CatchBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15288.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="15276.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="9699.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="9693.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CatchBall.GKHasBall" source="GKSeeBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4489.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4480.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3285.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3285.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="3285.0" y="2750.0" curvePoint="false"/>
 <arcpath id="005" x="9687.0" y="2750.0" curvePoint="false"/>
 <arcpath id="006" x="9687.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="9693.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to CatchBall.GKHasBall" source="GKClose2Ball" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3961.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3959.285714285714" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3325.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3325.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="3325.0" y="2754.0" curvePoint="false"/>
 <arcpath id="005" x="9693.0" y="2754.0" curvePoint="false"/>
 <arcpath id="006" x="9693.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="9693.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to CatchBall.GKHasBall" source="NOT_GKHasBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2734.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2740.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="2740.0" y="2864.0" curvePoint="false"/>
 <arcpath id="003" x="9696.0" y="2864.0" curvePoint="false"/>
 <arcpath id="004" x="9696.0" y="2856.0" curvePoint="false"/>
 <arcpath id="005" x="9693.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to action.CatchBall" source="CatchBall.GKHasBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9693.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="9699.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="15276.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="15288.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKSeeBall" source="CatchBall.GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9693.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="9687.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="9687.0" y="2750.0" curvePoint="false"/>
 <arcpath id="003" x="3285.0" y="2750.0" curvePoint="false"/>
 <arcpath id="004" x="3285.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="3285.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="4480.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="4489.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKClose2Ball" source="CatchBall.GKHasBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9693.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="9693.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="9693.0" y="2754.0" curvePoint="false"/>
 <arcpath id="003" x="3325.0" y="2754.0" curvePoint="false"/>
 <arcpath id="004" x="3325.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="3325.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="3959.285714285714" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="3961.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKHasBall" source="CatchBall.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9693.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="9690.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="9690.0" y="2860.0" curvePoint="false"/>
 <arcpath id="003" x="2615.8" y="2860.0" curvePoint="false"/>
 <arcpath id="004" x="2615.8" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="2623.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15869.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15857.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="9456.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="9453.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4489.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4477.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="9465.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="9453.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3163.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3151.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="2845.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="2845.0" y="2196.0" curvePoint="false"/>
 <arcpath id="004" x="2845.0" y="2252.0" curvePoint="false"/>
 <arcpath id="005" x="2845.0" y="2306.0" curvePoint="false"/>
 <arcpath id="006" x="2985.0" y="2362.0" curvePoint="false"/>
 <arcpath id="007" x="2985.0" y="2416.0" curvePoint="false"/>
 <arcpath id="008" x="9450.0" y="2472.0" curvePoint="false"/>
 <arcpath id="009" x="9453.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4357.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4354.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="9459.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="9453.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInCloseGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3043.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3043.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="9441.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="9453.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9453.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="9456.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="15857.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="15869.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9453.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="9465.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4477.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4489.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9453.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="9450.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="2985.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="2985.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="2845.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="2845.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="2845.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="2845.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="3151.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="3163.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9453.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="9453.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4247.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4253.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to NOT_GKInCloseGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9453.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="9447.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="3182.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="3182.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15869.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15865.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="10164.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="10161.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4489.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4483.857142857143" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="10173.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="10161.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3163.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3163.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="3385.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="3385.0" y="2196.0" curvePoint="false"/>
 <arcpath id="004" x="3385.0" y="2252.0" curvePoint="false"/>
 <arcpath id="005" x="3385.0" y="2306.0" curvePoint="false"/>
 <arcpath id="006" x="3205.0" y="2362.0" curvePoint="false"/>
 <arcpath id="007" x="3205.0" y="2416.0" curvePoint="false"/>
 <arcpath id="008" x="10158.0" y="2472.0" curvePoint="false"/>
 <arcpath id="009" x="10161.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4357.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4366.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="10167.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="10161.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3627.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3627.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="10149.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="10161.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10161.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="10164.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="15865.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="15869.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10161.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="10173.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4483.857142857143" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4489.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10161.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="10158.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="3205.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="3205.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="3385.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="3385.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="3385.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="3385.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="3163.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="3163.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10161.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="10161.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4259.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4253.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10161.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="10155.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="3780.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="3780.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15869.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15861.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="9822.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="9819.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4489.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4480.428571428572" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="9831.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="9819.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3163.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3157.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="3325.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="3325.0" y="2196.0" curvePoint="false"/>
 <arcpath id="004" x="3325.0" y="2252.0" curvePoint="false"/>
 <arcpath id="005" x="3325.0" y="2306.0" curvePoint="false"/>
 <arcpath id="006" x="3145.0" y="2362.0" curvePoint="false"/>
 <arcpath id="007" x="3145.0" y="2416.0" curvePoint="false"/>
 <arcpath id="008" x="9816.0" y="2472.0" curvePoint="false"/>
 <arcpath id="009" x="9819.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4357.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4360.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="9825.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="9819.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInOffGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3349.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3349.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="9807.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="9819.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9819.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="9822.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="15861.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="15869.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9819.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="9831.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4480.428571428572" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4489.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9819.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="9816.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="3145.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="3145.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="3325.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="3325.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="3325.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="3325.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="3157.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="3163.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9819.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="9819.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4253.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4253.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9819.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="9813.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="3474.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="3474.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.BallStopped" source="action.DefendOnGoalLine" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15869.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15869.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="12107.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="12104.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.BallStopped" source="GKSeeBall" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4489.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4497.571428571428" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="12098.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="12104.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.BallStopped" source="GKInPosition" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3163.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3175.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="5425.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="5425.0" y="2196.0" curvePoint="false"/>
 <arcpath id="004" x="5425.0" y="2252.0" curvePoint="false"/>
 <arcpath id="005" x="5425.0" y="2306.0" curvePoint="false"/>
 <arcpath id="006" x="5425.0" y="2362.0" curvePoint="false"/>
 <arcpath id="007" x="5425.0" y="2416.0" curvePoint="false"/>
 <arcpath id="008" x="12101.0" y="2472.0" curvePoint="false"/>
 <arcpath id="009" x="12104.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to DefendOnGoalLine.BallStopped" source="NOT_BallStopped" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5306.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="5312.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="12110.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="12104.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to action.DefendOnGoalLine" source="DefendOnGoalLine.BallStopped" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12104.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="12107.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="15869.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="15869.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to GKSeeBall" source="DefendOnGoalLine.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12104.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="12098.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4497.571428571428" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4489.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to GKInPosition" source="DefendOnGoalLine.BallStopped" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12104.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="12101.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="5425.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="5425.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="5425.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="5425.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="5425.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="5425.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="3175.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="3163.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to BallStopped" source="DefendOnGoalLine.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12104.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="12104.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="5187.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="5181.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to Go2HomePosition.GKInPosition" source="action.Go2HomePosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14728.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="14719.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="9533.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="9533.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPosition to Go2HomePosition.GKInPosition" source="NOT_GKInPosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3295.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3295.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="9536.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="9533.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Go2HomePosition.GKInPosition to action.Go2HomePosition" source="Go2HomePosition.GKInPosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9533.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="9533.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="14719.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="14728.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Go2HomePosition.GKInPosition to GKInPosition" source="Go2HomePosition.GKInPosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9533.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="9530.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="3154.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="3163.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to GoTowardsTheBall.GKClose2Ball" source="action.GoTowardsTheBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15188.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="15185.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="9333.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="9333.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GoTowardsTheBall.GKClose2Ball" source="GKSeeBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4489.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4490.714285714285" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="10771.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="10771.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="10155.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="10155.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="10155.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="10155.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="10155.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="10155.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="10155.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="10155.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="10155.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="10155.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="8915.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="8915.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="9339.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="9333.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to GoTowardsTheBall.GKClose2Ball" source="NOT_GKClose2Ball" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4093.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4087.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="9355.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="9355.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="9355.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="9355.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="9055.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="9055.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="9055.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="9055.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="9055.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="9055.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="8435.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="8435.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="8435.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="8435.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="9327.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="9333.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to action.GoTowardsTheBall" source="GoTowardsTheBall.GKClose2Ball" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9333.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="9333.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="15185.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="15188.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKSeeBall" source="GoTowardsTheBall.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9333.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="9339.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="8915.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="8915.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="10155.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="10155.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="10155.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="10155.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="10155.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="10155.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="10155.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="10155.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="10155.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="10155.0" y="2416.0" curvePoint="false"/>
 <arcpath id="014" x="10771.0" y="2472.0" curvePoint="false"/>
 <arcpath id="015" x="10771.0" y="2526.0" curvePoint="false"/>
 <arcpath id="016" x="4490.714285714285" y="2582.0" curvePoint="false"/>
 <arcpath id="017" x="4489.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKClose2Ball" source="GoTowardsTheBall.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9333.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="9333.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="8735.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="8735.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="9475.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="9475.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="9475.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="9475.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="9735.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="9735.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="9735.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="9735.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="9555.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="9555.0" y="2416.0" curvePoint="false"/>
 <arcpath id="014" x="9791.0" y="2472.0" curvePoint="false"/>
 <arcpath id="015" x="9791.0" y="2526.0" curvePoint="false"/>
 <arcpath id="016" x="3949.0" y="2582.0" curvePoint="false"/>
 <arcpath id="017" x="3961.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.StopGK to StopGK.GKStopped" source="action.StopGK" target="StopGK.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12708.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="12705.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="6733.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="6733.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKStopped to StopGK.GKStopped" source="NOT_GKStopped" target="StopGK.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="354.0" y="5135.0" curvePoint="false"/>
 <arcpath id="001" x="357.0" y="5112.0" curvePoint="false"/>
 <arcpath id="002" x="6736.0" y="5056.0" curvePoint="false"/>
 <arcpath id="003" x="6733.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="StopGK.GKStopped to action.StopGK" source="StopGK.GKStopped" target="action.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6733.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="6733.0" y="5002.0" curvePoint="false"/>
 <arcpath id="002" x="12705.0" y="4946.0" curvePoint="false"/>
 <arcpath id="003" x="12708.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="StopGK.GKStopped to GKStopped" source="StopGK.GKStopped" target="GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6733.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="6730.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="243.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="243.0" y="5135.0" curvePoint="false"/>
</arc>
<arc id="GKTask.begin to GKTask.when.NOT_GKHasBall" source="GKTask.begin" target="GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15528.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="15528.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="15530.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="15530.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="15643.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="15643.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to GKTask.when.NOT_GKHasBall" source="NOT_GKHasBall" target="GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2734.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2746.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="16690.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="16690.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="16690.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="16690.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="16890.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="16890.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="17810.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="17810.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="17810.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="17810.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="17810.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="17810.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="17810.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="17810.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="17810.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="17810.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="17810.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="17810.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="17810.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="17810.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="17810.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="17810.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="17810.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="17810.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="17810.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="17810.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="16950.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="16950.0" y="1372.0" curvePoint="false"/>
 <arcpath id="030" x="17190.0" y="1316.0" curvePoint="false"/>
 <arcpath id="031" x="17190.0" y="1262.0" curvePoint="false"/>
 <arcpath id="032" x="17490.0" y="1206.0" curvePoint="false"/>
 <arcpath id="033" x="17490.0" y="1152.0" curvePoint="false"/>
 <arcpath id="034" x="17490.0" y="1096.0" curvePoint="false"/>
 <arcpath id="035" x="17490.0" y="1042.0" curvePoint="false"/>
 <arcpath id="036" x="17490.0" y="986.0" curvePoint="false"/>
 <arcpath id="037" x="17490.0" y="932.0" curvePoint="false"/>
 <arcpath id="038" x="17490.0" y="876.0" curvePoint="false"/>
 <arcpath id="039" x="17490.0" y="822.0" curvePoint="false"/>
 <arcpath id="040" x="17670.0" y="766.0" curvePoint="false"/>
 <arcpath id="041" x="17670.0" y="712.0" curvePoint="false"/>
 <arcpath id="042" x="17670.0" y="656.0" curvePoint="false"/>
 <arcpath id="043" x="17670.0" y="602.0" curvePoint="false"/>
 <arcpath id="044" x="17670.0" y="546.0" curvePoint="false"/>
 <arcpath id="045" x="17670.0" y="492.0" curvePoint="false"/>
 <arcpath id="046" x="17670.0" y="436.0" curvePoint="false"/>
 <arcpath id="047" x="17670.0" y="382.0" curvePoint="false"/>
 <arcpath id="048" x="15646.0" y="326.0" curvePoint="false"/>
 <arcpath id="049" x="15643.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.NOT_GKHasBall to GKTask.when.NOT_GKHasBall.held" source="GKTask.when.NOT_GKHasBall" target="GKTask.when.NOT_GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15643.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="15640.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="15448.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="15448.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.NOT_GKHasBall to NOT_GKHasBall" source="GKTask.when.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15643.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="15646.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="17670.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="17670.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="17670.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="17670.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="17670.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="17670.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="17670.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="17670.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="17490.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="17490.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="17490.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="17490.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="17490.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="17490.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="17490.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="17490.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="17190.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="17190.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="16950.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="16950.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="17810.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="17810.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="17810.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="17810.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="17810.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="17810.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="17810.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="17810.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="17810.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="17810.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="17810.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="17810.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="17810.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="17810.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="17810.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="17810.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="17810.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="17810.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="17810.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="17810.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="16890.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="16890.0" y="2636.0" curvePoint="false"/>
 <arcpath id="044" x="16690.0" y="2692.0" curvePoint="false"/>
 <arcpath id="045" x="16690.0" y="2746.0" curvePoint="false"/>
 <arcpath id="046" x="16690.0" y="2802.0" curvePoint="false"/>
 <arcpath id="047" x="16690.0" y="2856.0" curvePoint="false"/>
 <arcpath id="048" x="2746.0" y="2912.0" curvePoint="false"/>
 <arcpath id="049" x="2734.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.NOT_GKHasBall.held to GKTask.call.GKDefend" source="GKTask.when.NOT_GKHasBall.held" target="GKTask.call.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15448.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="15448.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="15448.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="15448.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKDefend to task.GKDefend" source="GKTask.call.GKDefend" target="task.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15448.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="15445.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="12919.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="12919.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKDefend to GKDefend.begin" source="GKTask.call.GKDefend" target="GKDefend.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15448.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="15451.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="15568.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="15568.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.begin to GKDefend.when.GKSeeBall" source="GKDefend.begin" target="GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15568.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="15565.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="15428.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="15428.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GKDefend.when.GKSeeBall" source="GKSeeBall" target="GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4489.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4501.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="16458.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="16458.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="16625.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="16625.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="16465.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="16465.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="16444.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="16444.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="16210.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="16210.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="16210.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="16210.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="15250.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="15250.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="15764.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="15764.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="16027.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="16027.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="16313.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="16313.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="16146.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="16146.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="15410.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="15410.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="15010.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="15010.0" y="1152.0" curvePoint="false"/>
 <arcpath id="028" x="15010.0" y="1096.0" curvePoint="false"/>
 <arcpath id="029" x="15010.0" y="1042.0" curvePoint="false"/>
 <arcpath id="030" x="15856.0" y="986.0" curvePoint="false"/>
 <arcpath id="031" x="15856.0" y="932.0" curvePoint="false"/>
 <arcpath id="032" x="15856.0" y="876.0" curvePoint="false"/>
 <arcpath id="033" x="15856.0" y="822.0" curvePoint="false"/>
 <arcpath id="034" x="15431.0" y="766.0" curvePoint="false"/>
 <arcpath id="035" x="15428.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.GKSeeBall to GKDefend.when.GKSeeBall.held" source="GKDefend.when.GKSeeBall" target="GKDefend.when.GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15428.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="15425.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="15348.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="15348.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.GKSeeBall to GKSeeBall" source="GKDefend.when.GKSeeBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15428.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="15431.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="15856.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="15856.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="15856.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="15856.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="15010.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="15010.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="15010.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="15010.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="15410.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="15410.0" y="1316.0" curvePoint="false"/>
 <arcpath id="012" x="16146.0" y="1372.0" curvePoint="false"/>
 <arcpath id="013" x="16146.0" y="1426.0" curvePoint="false"/>
 <arcpath id="014" x="16313.0" y="1482.0" curvePoint="false"/>
 <arcpath id="015" x="16313.0" y="1536.0" curvePoint="false"/>
 <arcpath id="016" x="16027.0" y="1592.0" curvePoint="false"/>
 <arcpath id="017" x="16027.0" y="1646.0" curvePoint="false"/>
 <arcpath id="018" x="15764.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="15764.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="15250.0" y="1812.0" curvePoint="false"/>
 <arcpath id="021" x="15250.0" y="1866.0" curvePoint="false"/>
 <arcpath id="022" x="16210.0" y="1922.0" curvePoint="false"/>
 <arcpath id="023" x="16210.0" y="1976.0" curvePoint="false"/>
 <arcpath id="024" x="16210.0" y="2032.0" curvePoint="false"/>
 <arcpath id="025" x="16210.0" y="2086.0" curvePoint="false"/>
 <arcpath id="026" x="16444.0" y="2142.0" curvePoint="false"/>
 <arcpath id="027" x="16444.0" y="2196.0" curvePoint="false"/>
 <arcpath id="028" x="16465.0" y="2252.0" curvePoint="false"/>
 <arcpath id="029" x="16465.0" y="2306.0" curvePoint="false"/>
 <arcpath id="030" x="16625.0" y="2362.0" curvePoint="false"/>
 <arcpath id="031" x="16625.0" y="2416.0" curvePoint="false"/>
 <arcpath id="032" x="16458.0" y="2472.0" curvePoint="false"/>
 <arcpath id="033" x="16458.0" y="2526.0" curvePoint="false"/>
 <arcpath id="034" x="4501.0" y="2582.0" curvePoint="false"/>
 <arcpath id="035" x="4489.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.GKSeeBall.held to GKDefend.call.BallInterception" source="GKDefend.when.GKSeeBall.held" target="GKDefend.call.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15348.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="15348.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="15348.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="15348.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.call.BallInterception to task.BallInterception" source="GKDefend.call.BallInterception" target="task.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15348.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="15345.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="12948.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="12948.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.call.BallInterception to BallInterception.begin" source="GKDefend.call.BallInterception" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15348.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="15351.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="15628.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="15628.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInPenaltyArea" source="BallInterception.begin" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15628.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="15625.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="15735.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="15735.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4779.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4785.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="4785.0" y="2542.0" curvePoint="false"/>
 <arcpath id="003" x="16690.0" y="2542.0" curvePoint="false"/>
 <arcpath id="004" x="16690.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="16690.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="16690.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="16690.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="16690.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="16690.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="16690.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="16690.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="16690.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="16690.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="16690.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="16690.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="16850.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="16850.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="17050.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="17050.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="17050.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="17050.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="17050.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="17050.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="16870.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="16870.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="17150.0" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="17150.0" y="1262.0" curvePoint="false"/>
 <arcpath id="028" x="15738.0" y="1206.0" curvePoint="false"/>
 <arcpath id="029" x="15735.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInterception.when.BallInPenaltyArea.held" source="BallInterception.when.BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15735.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="15732.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="15350.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="15350.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="15808.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="15808.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15735.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="15738.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="17150.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="17150.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="16870.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="16870.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="17050.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="17050.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="17050.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="17050.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="17050.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="17050.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="16850.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="16850.0" y="1866.0" curvePoint="false"/>
 <arcpath id="014" x="16690.0" y="1922.0" curvePoint="false"/>
 <arcpath id="015" x="16690.0" y="1976.0" curvePoint="false"/>
 <arcpath id="016" x="16690.0" y="2032.0" curvePoint="false"/>
 <arcpath id="017" x="16690.0" y="2086.0" curvePoint="false"/>
 <arcpath id="018" x="16690.0" y="2142.0" curvePoint="false"/>
 <arcpath id="019" x="16690.0" y="2196.0" curvePoint="false"/>
 <arcpath id="020" x="16690.0" y="2252.0" curvePoint="false"/>
 <arcpath id="021" x="16690.0" y="2306.0" curvePoint="false"/>
 <arcpath id="022" x="16690.0" y="2362.0" curvePoint="false"/>
 <arcpath id="023" x="16690.0" y="2416.0" curvePoint="false"/>
 <arcpath id="024" x="16690.0" y="2472.0" curvePoint="false"/>
 <arcpath id="025" x="16690.0" y="2526.0" curvePoint="false"/>
 <arcpath id="026" x="16690.0" y="2542.0" curvePoint="false"/>
 <arcpath id="027" x="4785.0" y="2542.0" curvePoint="false"/>
 <arcpath id="028" x="4785.0" y="2582.0" curvePoint="false"/>
 <arcpath id="029" x="4779.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T0" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15808.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="15802.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="15777.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="15777.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0 to BallInterception.LeaveOrStay.T0.taken" source="BallInterception.LeaveOrStay.T0" target="BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15777.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="15777.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="15397.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="15397.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0.taken to BallInterception.call.LeaveGoal" source="BallInterception.LeaveOrStay.T0.taken" target="BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15397.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="15397.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="15168.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="15168.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to task.LeaveGoal" source="BallInterception.call.LeaveGoal" target="task.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15168.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="15165.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="13628.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="13628.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to LeaveGoal.begin" source="BallInterception.call.LeaveGoal" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15168.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="15171.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="15528.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="15528.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.NOT_GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15528.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="15528.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="15165.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="15165.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball" source="NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4093.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4099.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="4099.0" y="2530.0" curvePoint="false"/>
 <arcpath id="003" x="15758.0" y="2530.0" curvePoint="false"/>
 <arcpath id="004" x="15758.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="15758.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="15821.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="15821.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="15581.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="15581.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="15520.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="15520.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="15150.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="15150.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="15162.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="15165.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball.held" source="LeaveGoal.when.NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15165.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="15168.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="15330.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="15330.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="15568.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="15568.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to NOT_GKClose2Ball" source="LeaveGoal.when.NOT_GKClose2Ball" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15165.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="15162.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="15150.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="15150.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="15520.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="15520.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="15581.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="15581.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="15821.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="15821.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="15758.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="15758.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="15758.0" y="2530.0" curvePoint="false"/>
 <arcpath id="013" x="4099.0" y="2530.0" curvePoint="false"/>
 <arcpath id="014" x="4099.0" y="2582.0" curvePoint="false"/>
 <arcpath id="015" x="4093.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball.held to LeaveGoal.start.CloseTheShotAngle" source="LeaveGoal.when.NOT_GKClose2Ball.held" target="LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15568.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="15568.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="15629.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="15629.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to action.CloseTheShotAngle" source="LeaveGoal.start.CloseTheShotAngle" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15629.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="15632.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="16078.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="16078.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to LeaveGoal.CloseTheShotAngle.running" source="LeaveGoal.start.CloseTheShotAngle" target="LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15629.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="15626.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="15288.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="15288.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to LeaveGoal.stop.CloseTheShotAngle" source="action.CloseTheShotAngle" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16078.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="16084.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="15291.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="15288.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CloseTheShotAngle.running to LeaveGoal.stop.CloseTheShotAngle" source="LeaveGoal.CloseTheShotAngle.running" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15288.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15288.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="15285.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="15288.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.stop.CloseTheShotAngle" source="GKClose2Ball" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3961.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3961.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="15285.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="15288.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to LeaveGoal.loop" source="LeaveGoal.stop.CloseTheShotAngle" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15288.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="15291.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="15090.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="15090.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="15757.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="15757.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="16024.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="16024.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="15590.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="15590.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="15659.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="15668.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to GKClose2Ball" source="LeaveGoal.stop.CloseTheShotAngle" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15288.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="15285.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="3961.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="3961.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15528.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="15522.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="14928.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="14928.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.when.GKClose2Ball" source="GKClose2Ball" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3961.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3967.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="3967.0" y="2534.0" curvePoint="false"/>
 <arcpath id="003" x="15768.0" y="2534.0" curvePoint="false"/>
 <arcpath id="004" x="15768.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="15768.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="15831.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="15831.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="15591.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="15591.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="15530.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="15530.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="15210.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="15210.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="14931.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="14928.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to LeaveGoal.when.GKClose2Ball.held" source="LeaveGoal.when.GKClose2Ball" target="LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14928.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="14925.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="14910.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="14910.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="14928.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="14928.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to GKClose2Ball" source="LeaveGoal.when.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14928.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="14931.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="15210.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="15210.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="15530.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="15530.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="15591.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="15591.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="15831.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="15831.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="15768.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="15768.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="15768.0" y="2534.0" curvePoint="false"/>
 <arcpath id="013" x="3967.0" y="2534.0" curvePoint="false"/>
 <arcpath id="014" x="3967.0" y="2582.0" curvePoint="false"/>
 <arcpath id="015" x="3961.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T1" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14928.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="14931.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="15048.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="15048.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1 to LeaveGoal.KickOrCatch.T1.taken" source="LeaveGoal.KickOrCatch.T1" target="LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15048.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="15048.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="15581.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="15581.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1.taken to LeaveGoal.start.KickBall" source="LeaveGoal.KickOrCatch.T1.taken" target="LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15581.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15581.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="15560.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="15560.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to action.KickBall" source="LeaveGoal.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15560.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="15557.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="15190.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="15190.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="15788.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="15785.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to LeaveGoal.KickBall.running" source="LeaveGoal.start.KickBall" target="LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15560.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="15563.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="15870.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="15870.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="16128.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="16128.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to LeaveGoal.stop.KickBall" source="action.KickBall" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15785.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="15791.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="16282.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="16282.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickBall.running to LeaveGoal.stop.KickBall" source="LeaveGoal.KickBall.running" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16128.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="16128.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="16288.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="16282.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.KickBall" source="NOT_GKClose2Ball" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4093.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4096.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3405.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3405.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="16276.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="16282.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to LeaveGoal.loop" source="LeaveGoal.stop.KickBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16282.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="16282.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="15710.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="15710.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="15677.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="15668.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to NOT_GKClose2Ball" source="LeaveGoal.stop.KickBall" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16282.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="16276.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="3405.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="3405.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="4096.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="4093.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T2" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14928.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="14925.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="14468.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="14468.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2 to LeaveGoal.KickOrCatch.T2.taken" source="LeaveGoal.KickOrCatch.T2" target="LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14468.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="14468.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="14707.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="14707.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2.taken to LeaveGoal.start.CatchBall" source="LeaveGoal.KickOrCatch.T2.taken" target="LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14707.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="14707.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="14706.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="14706.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to action.CatchBall" source="LeaveGoal.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14706.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="14703.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="14410.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="14410.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="15285.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="15288.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to LeaveGoal.CatchBall.running" source="LeaveGoal.start.CatchBall" target="LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14706.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="14709.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="14670.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="14670.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="15528.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="15528.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall" source="action.CatchBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15288.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="15294.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="15489.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="15492.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15528.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="15525.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="15495.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="15492.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.stop.CatchBall" source="GKHasBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2623.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2635.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="2635.0" y="2876.0" curvePoint="false"/>
 <arcpath id="003" x="15489.0" y="2876.0" curvePoint="false"/>
 <arcpath id="004" x="15489.0" y="2856.0" curvePoint="false"/>
 <arcpath id="005" x="15492.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15492.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="15495.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="15670.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="15670.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="15671.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="15668.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to GKHasBall" source="LeaveGoal.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15492.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="15489.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="15489.0" y="2876.0" curvePoint="false"/>
 <arcpath id="003" x="2635.0" y="2876.0" curvePoint="false"/>
 <arcpath id="004" x="2635.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="2623.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall_2" source="action.CatchBall" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15288.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="15300.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="16052.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="16052.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall_2" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15528.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="15531.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="16058.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="16052.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.CatchBall_2" source="NOT_GKClose2Ball" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4093.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4090.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3205.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3205.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="16046.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="16052.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall_2" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16052.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="16052.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="15630.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="15630.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="15665.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="15668.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to NOT_GKClose2Ball" source="LeaveGoal.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16052.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="16046.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="3205.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="3205.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="4090.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="4093.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.exit" source="LeaveGoal.loop" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15668.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="15665.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="15331.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="15328.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.loop.exit" source="GKHasBall" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2623.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2626.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="2665.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="2665.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="15325.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="15328.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to LeaveGoal.end" source="LeaveGoal.loop.exit" target="LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15328.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="15328.0" y="3186.0" curvePoint="false"/>
 <arcpath id="002" x="15328.0" y="3242.0" curvePoint="false"/>
 <arcpath id="003" x="15328.0" y="3265.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to GKHasBall" source="LeaveGoal.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15328.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="15325.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="2665.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="2665.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="2626.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="2623.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.again" source="LeaveGoal.loop" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15668.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="15671.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="16388.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="16388.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to LeaveGoal.loop.again" source="NOT_GKHasBall" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2734.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2737.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="4125.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="4125.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="16382.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="16388.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to LeaveGoal.begin" source="LeaveGoal.loop.again" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16388.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="16394.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="18200.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="18200.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="18200.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="18200.0" y="2912.0" curvePoint="false"/>
 <arcpath id="006" x="18200.0" y="2856.0" curvePoint="false"/>
 <arcpath id="007" x="18200.0" y="2802.0" curvePoint="false"/>
 <arcpath id="008" x="18200.0" y="2746.0" curvePoint="false"/>
 <arcpath id="009" x="18200.0" y="2692.0" curvePoint="false"/>
 <arcpath id="010" x="18200.0" y="2636.0" curvePoint="false"/>
 <arcpath id="011" x="18200.0" y="2582.0" curvePoint="false"/>
 <arcpath id="012" x="18200.0" y="2526.0" curvePoint="false"/>
 <arcpath id="013" x="18200.0" y="2472.0" curvePoint="false"/>
 <arcpath id="014" x="18200.0" y="2416.0" curvePoint="false"/>
 <arcpath id="015" x="18200.0" y="2362.0" curvePoint="false"/>
 <arcpath id="016" x="18200.0" y="2306.0" curvePoint="false"/>
 <arcpath id="017" x="18200.0" y="2252.0" curvePoint="false"/>
 <arcpath id="018" x="18200.0" y="2196.0" curvePoint="false"/>
 <arcpath id="019" x="18200.0" y="2142.0" curvePoint="false"/>
 <arcpath id="020" x="18200.0" y="2086.0" curvePoint="false"/>
 <arcpath id="021" x="18200.0" y="2032.0" curvePoint="false"/>
 <arcpath id="022" x="18200.0" y="1976.0" curvePoint="false"/>
 <arcpath id="023" x="18200.0" y="1922.0" curvePoint="false"/>
 <arcpath id="024" x="15534.0" y="1866.0" curvePoint="false"/>
 <arcpath id="025" x="15528.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to NOT_GKHasBall" source="LeaveGoal.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16388.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="16382.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="4125.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="4125.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="2737.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="2734.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.end to LeaveGoal.finish" source="LeaveGoal.end" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15328.0" y="3265.0" curvePoint="false"/>
 <arcpath id="001" x="15328.0" y="3296.0" curvePoint="false"/>
 <arcpath id="002" x="15345.0" y="3352.0" curvePoint="false"/>
 <arcpath id="003" x="15348.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="task.LeaveGoal to LeaveGoal.finish" source="task.LeaveGoal" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13628.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="13628.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="13610.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="13610.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="13830.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="13830.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="13830.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="13830.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="13830.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="13830.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="13830.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="13830.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="13830.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="13830.0" y="2526.0" curvePoint="false"/>
 <arcpath id="014" x="13830.0" y="2582.0" curvePoint="false"/>
 <arcpath id="015" x="13830.0" y="2636.0" curvePoint="false"/>
 <arcpath id="016" x="14870.0" y="2692.0" curvePoint="false"/>
 <arcpath id="017" x="14870.0" y="2746.0" curvePoint="false"/>
 <arcpath id="018" x="14870.0" y="2802.0" curvePoint="false"/>
 <arcpath id="019" x="14870.0" y="2856.0" curvePoint="false"/>
 <arcpath id="020" x="15270.0" y="2912.0" curvePoint="false"/>
 <arcpath id="021" x="15270.0" y="2966.0" curvePoint="false"/>
 <arcpath id="022" x="15270.0" y="3022.0" curvePoint="false"/>
 <arcpath id="023" x="15270.0" y="3076.0" curvePoint="false"/>
 <arcpath id="024" x="15491.0" y="3132.0" curvePoint="false"/>
 <arcpath id="025" x="15491.0" y="3186.0" curvePoint="false"/>
 <arcpath id="026" x="15450.0" y="3242.0" curvePoint="false"/>
 <arcpath id="027" x="15450.0" y="3296.0" curvePoint="false"/>
 <arcpath id="028" x="15351.0" y="3352.0" curvePoint="false"/>
 <arcpath id="029" x="15348.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.finish to BallInterception.loop" source="LeaveGoal.finish" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15348.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="15348.0" y="3406.0" curvePoint="false"/>
 <arcpath id="002" x="15436.0" y="3462.0" curvePoint="false"/>
 <arcpath id="003" x="15448.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T1" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15808.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="15814.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="16341.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="16341.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1 to BallInterception.LeaveOrStay.T1.taken" source="BallInterception.LeaveOrStay.T1" target="BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16341.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="16341.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="16055.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="16055.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1.taken to BallInterception.start.DefendOnGoalLine" source="BallInterception.LeaveOrStay.T1.taken" target="BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16055.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="16055.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="15792.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="15792.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15792.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="15789.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="14912.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="14912.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="15743.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="15743.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="15570.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="15570.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="15930.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="15930.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="15930.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="15930.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="15869.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="15869.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to BallInterception.DefendOnGoalLine.running" source="BallInterception.start.DefendOnGoalLine" target="BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15792.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="15795.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="16948.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="16948.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15869.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15881.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="16845.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="16848.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running to BallInterception.stop.DefendOnGoalLine" source="BallInterception.DefendOnGoalLine.running" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16948.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="16948.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="16830.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="16830.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="16830.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="16830.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="16830.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="16830.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="16830.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="16830.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="16830.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="16830.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="16851.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="16848.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4946.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4955.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="4955.0" y="2546.0" curvePoint="false"/>
 <arcpath id="003" x="16845.0" y="2546.0" curvePoint="false"/>
 <arcpath id="004" x="16845.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="16848.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16848.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="16851.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="16170.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="16170.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="16340.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="16340.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="16473.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="16473.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="15850.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="15850.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="15850.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="15850.0" y="3076.0" curvePoint="false"/>
 <arcpath id="012" x="15650.0" y="3132.0" curvePoint="false"/>
 <arcpath id="013" x="15650.0" y="3186.0" curvePoint="false"/>
 <arcpath id="014" x="15650.0" y="3242.0" curvePoint="false"/>
 <arcpath id="015" x="15650.0" y="3296.0" curvePoint="false"/>
 <arcpath id="016" x="15650.0" y="3352.0" curvePoint="false"/>
 <arcpath id="017" x="15650.0" y="3406.0" curvePoint="false"/>
 <arcpath id="018" x="15460.0" y="3462.0" curvePoint="false"/>
 <arcpath id="019" x="15448.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16848.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="16845.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="16845.0" y="2546.0" curvePoint="false"/>
 <arcpath id="003" x="4955.0" y="2546.0" curvePoint="false"/>
 <arcpath id="004" x="4955.0" y="2582.0" curvePoint="false"/>
 <arcpath id="005" x="4946.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.Back" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15808.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="15808.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="16052.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="16052.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back to BallInterception.LeaveOrStay.Back.taken" source="BallInterception.LeaveOrStay.Back" target="BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16052.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="16052.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="15724.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="15724.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back.taken to BallInterception.start.Go2HomePosition" source="BallInterception.LeaveOrStay.Back.taken" target="BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15724.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="15724.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="15468.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="15468.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15468.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="15465.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="14734.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="14728.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to BallInterception.Go2HomePosition.running" source="BallInterception.start.Go2HomePosition" target="BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15468.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="15471.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="14940.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="14940.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14728.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="14737.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="15768.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="15771.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running to BallInterception.stop.Go2HomePosition" source="BallInterception.Go2HomePosition.running" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14940.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="14940.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="15774.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="15771.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition" source="GKInPosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3163.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3172.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="15768.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="15771.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to BallInterception.after.Go2HomePosition" source="BallInterception.stop.Go2HomePosition" target="BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15771.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="15774.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="16130.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="16130.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="16148.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="16148.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to GKInPosition" source="BallInterception.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15771.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="15768.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="3172.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="3163.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition to BallInterception.start.DefendOnGoalLine_2" source="BallInterception.after.Go2HomePosition" target="BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16148.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="16148.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="16148.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="16148.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_2" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16148.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="16145.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="15875.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="15869.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to BallInterception.DefendOnGoalLine.running_2" source="BallInterception.start.DefendOnGoalLine_2" target="BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16148.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="16151.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="16294.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="16294.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_2" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15869.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15877.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="16145.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="16148.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_2 to BallInterception.stop.DefendOnGoalLine_2" source="BallInterception.DefendOnGoalLine.running_2" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16294.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="16294.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="16151.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="16148.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4946.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4949.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="16145.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="16148.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16148.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="16151.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="15050.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="15050.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="15747.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="15747.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="16014.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="16014.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="15430.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="15430.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="15430.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="15430.0" y="3076.0" curvePoint="false"/>
 <arcpath id="012" x="15610.0" y="3132.0" curvePoint="false"/>
 <arcpath id="013" x="15610.0" y="3186.0" curvePoint="false"/>
 <arcpath id="014" x="15610.0" y="3242.0" curvePoint="false"/>
 <arcpath id="015" x="15610.0" y="3296.0" curvePoint="false"/>
 <arcpath id="016" x="15610.0" y="3352.0" curvePoint="false"/>
 <arcpath id="017" x="15610.0" y="3406.0" curvePoint="false"/>
 <arcpath id="018" x="15455.2" y="3462.0" curvePoint="false"/>
 <arcpath id="019" x="15448.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16148.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="16145.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4949.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4946.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInCloseGoal" source="BallInterception.begin" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15628.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="15619.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="15428.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="15428.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4603.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="4603.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="15425.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="15428.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInterception.when.BallInCloseGoal.held" source="BallInterception.when.BallInCloseGoal" target="BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15428.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="15431.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="14730.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="14730.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="15128.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="15128.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15428.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="15425.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="4603.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="4603.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal.held to BallInterception.start.GoTowardsTheBall" source="BallInterception.when.BallInCloseGoal.held" target="BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15128.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="15128.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="15128.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="15128.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to action.GoTowardsTheBall" source="BallInterception.start.GoTowardsTheBall" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15128.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="15131.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="15188.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="15188.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to BallInterception.GoTowardsTheBall.running" source="BallInterception.start.GoTowardsTheBall" target="BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15128.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="15125.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="13988.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="13988.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to BallInterception.stop.GoTowardsTheBall" source="action.GoTowardsTheBall" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15188.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="15191.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="14071.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="14068.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.GoTowardsTheBall.running to BallInterception.stop.GoTowardsTheBall" source="BallInterception.GoTowardsTheBall.running" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13988.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="13988.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="14065.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="14068.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallInterception.stop.GoTowardsTheBall" source="GKClose2Ball" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3961.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3973.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="3973.0" y="2538.0" curvePoint="false"/>
 <arcpath id="003" x="15778.0" y="2538.0" curvePoint="false"/>
 <arcpath id="004" x="15778.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="15778.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="15841.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="15841.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="15601.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="15601.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="15540.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="15540.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="15250.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="15250.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="15412.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="15412.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="14490.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="14490.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="14071.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="14068.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to BallInterception.after.GoTowardsTheBall" source="BallInterception.stop.GoTowardsTheBall" target="BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14068.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="14065.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="13774.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="13774.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to GKClose2Ball" source="BallInterception.stop.GoTowardsTheBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14068.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="14071.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="14490.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="14490.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="15412.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="15412.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="15250.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="15250.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="15540.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="15540.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="15601.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="15601.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="15841.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="15841.0" y="2416.0" curvePoint="false"/>
 <arcpath id="014" x="15778.0" y="2472.0" curvePoint="false"/>
 <arcpath id="015" x="15778.0" y="2526.0" curvePoint="false"/>
 <arcpath id="016" x="15778.0" y="2538.0" curvePoint="false"/>
 <arcpath id="017" x="3973.0" y="2538.0" curvePoint="false"/>
 <arcpath id="018" x="3973.0" y="2582.0" curvePoint="false"/>
 <arcpath id="019" x="3961.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.GoTowardsTheBall to BallInterception.start.CatchBall" source="BallInterception.after.GoTowardsTheBall" target="BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13774.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="13774.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="13688.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="13688.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to action.CatchBall" source="BallInterception.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13688.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="13691.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="14230.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="14230.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="14230.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="14230.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="14230.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="14230.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="14679.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="14679.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="14678.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="14678.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="14450.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="14450.0" y="2636.0" curvePoint="false"/>
 <arcpath id="014" x="15291.0" y="2692.0" curvePoint="false"/>
 <arcpath id="015" x="15288.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to BallInterception.CatchBall.running" source="BallInterception.start.CatchBall" target="BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13688.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="13685.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="13910.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="13910.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="13928.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="13928.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall" source="action.CatchBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15288.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="15282.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="14951.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="14948.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13928.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="13925.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="13890.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="13890.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="13890.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="13890.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="13890.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="13890.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="13890.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="13890.0" y="2636.0" curvePoint="false"/>
 <arcpath id="010" x="14930.0" y="2692.0" curvePoint="false"/>
 <arcpath id="011" x="14930.0" y="2746.0" curvePoint="false"/>
 <arcpath id="012" x="14945.0" y="2802.0" curvePoint="false"/>
 <arcpath id="013" x="14948.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.stop.CatchBall" source="GKHasBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2623.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2630.2" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="14945.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="14948.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to BallInterception.loop" source="BallInterception.stop.CatchBall" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14948.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="14951.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="15350.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="15350.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="15350.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="15350.0" y="3076.0" curvePoint="false"/>
 <arcpath id="006" x="15530.0" y="3132.0" curvePoint="false"/>
 <arcpath id="007" x="15530.0" y="3186.0" curvePoint="false"/>
 <arcpath id="008" x="15530.0" y="3242.0" curvePoint="false"/>
 <arcpath id="009" x="15530.0" y="3296.0" curvePoint="false"/>
 <arcpath id="010" x="15530.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="15530.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="15445.6" y="3462.0" curvePoint="false"/>
 <arcpath id="013" x="15448.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to GKHasBall" source="BallInterception.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14948.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="14945.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="2630.2" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="2623.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall_2" source="action.CatchBall" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15288.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="15288.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="15219.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="15213.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall_2" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13928.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="13931.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="13930.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="13930.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="13930.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="13930.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="13930.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="13930.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="13930.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="13930.0" y="2636.0" curvePoint="false"/>
 <arcpath id="010" x="14970.0" y="2692.0" curvePoint="false"/>
 <arcpath id="011" x="14970.0" y="2746.0" curvePoint="false"/>
 <arcpath id="012" x="15213.0" y="2802.0" curvePoint="false"/>
 <arcpath id="013" x="15213.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to BallInterception.stop.CatchBall_2" source="NOT_GKClose2Ball" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4093.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4084.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3141.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3141.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="15207.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="15213.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to BallInterception.loop" source="BallInterception.stop.CatchBall_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15213.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="15213.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="15310.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="15310.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="15310.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="15310.0" y="3076.0" curvePoint="false"/>
 <arcpath id="006" x="15501.0" y="3132.0" curvePoint="false"/>
 <arcpath id="007" x="15501.0" y="3186.0" curvePoint="false"/>
 <arcpath id="008" x="15490.0" y="3242.0" curvePoint="false"/>
 <arcpath id="009" x="15490.0" y="3296.0" curvePoint="false"/>
 <arcpath id="010" x="15490.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="15490.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="15440.8" y="3462.0" curvePoint="false"/>
 <arcpath id="013" x="15448.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to NOT_GKClose2Ball" source="BallInterception.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15213.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="15207.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="3141.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="3141.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="4084.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="4093.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInOffGoal" source="BallInterception.begin" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15628.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="15631.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="16056.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="16056.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5383.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="5383.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="16053.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="16056.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInterception.when.BallInOffGoal.held" source="BallInterception.when.BallInOffGoal" target="BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16056.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="16059.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="14890.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="14890.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="15470.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="15470.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInOffGoal" source="BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16056.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="16053.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="5383.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="5383.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal.held to BallInterception.start.Go2HomePosition_2" source="BallInterception.when.BallInOffGoal.held" target="BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15470.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="15470.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="15449.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="15449.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition_2" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15449.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="15452.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="15686.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="15686.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="15415.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="15415.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="15415.0" y="1760.0" curvePoint="false"/>
 <arcpath id="007" x="14722.0" y="1760.0" curvePoint="false"/>
 <arcpath id="008" x="14722.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="14728.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to BallInterception.Go2HomePosition.running_2" source="BallInterception.start.Go2HomePosition_2" target="BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15449.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="15446.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="14333.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="14333.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition_2" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14728.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="14731.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="15443.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="15440.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running_2 to BallInterception.stop.Go2HomePosition_2" source="BallInterception.Go2HomePosition.running_2" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14333.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="14333.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="14374.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="14374.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="14530.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="14530.0" y="1866.0" curvePoint="false"/>
 <arcpath id="006" x="15437.0" y="1922.0" curvePoint="false"/>
 <arcpath id="007" x="15440.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition_2" source="GKInPosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3163.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3166.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="15437.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="15440.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to BallInterception.after.Go2HomePosition_2" source="BallInterception.stop.Go2HomePosition_2" target="BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15440.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="15443.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="15110.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="15110.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="15210.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="15210.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to GKInPosition" source="BallInterception.stop.Go2HomePosition_2" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15440.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="15437.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="3166.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="3163.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition_2 to BallInterception.start.DefendOnGoalLine_3" source="BallInterception.after.Go2HomePosition_2" target="BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15210.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="15210.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="15264.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="15264.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_3" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15264.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="15267.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="15863.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="15869.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to BallInterception.DefendOnGoalLine.running_3" source="BallInterception.start.DefendOnGoalLine_3" target="BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15264.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="15261.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="14348.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="14348.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_3" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15869.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15873.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="14374.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="14368.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_3 to BallInterception.stop.DefendOnGoalLine_3" source="BallInterception.DefendOnGoalLine.running_3" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14348.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="14348.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="14368.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="14368.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5522.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="5516.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="1105.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="1105.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="1105.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="1105.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="1105.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="1105.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="1105.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="1105.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="1485.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="1485.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="1485.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="1485.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="1725.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="1725.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="1725.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="1725.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="1725.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="1725.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="1905.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="1905.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="14362.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="14368.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_3" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14368.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="14368.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="14350.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="14350.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="15230.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="15230.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="15690.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="15690.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="15390.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="15390.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="15390.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="15390.0" y="3076.0" curvePoint="false"/>
 <arcpath id="012" x="15570.0" y="3132.0" curvePoint="false"/>
 <arcpath id="013" x="15570.0" y="3186.0" curvePoint="false"/>
 <arcpath id="014" x="15570.0" y="3242.0" curvePoint="false"/>
 <arcpath id="015" x="15570.0" y="3296.0" curvePoint="false"/>
 <arcpath id="016" x="15570.0" y="3352.0" curvePoint="false"/>
 <arcpath id="017" x="15570.0" y="3406.0" curvePoint="false"/>
 <arcpath id="018" x="15450.4" y="3462.0" curvePoint="false"/>
 <arcpath id="019" x="15448.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14368.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="14362.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="1905.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="1905.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="1725.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="1725.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="1725.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="1725.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="1725.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="1725.0" y="2032.0" curvePoint="false"/>
 <arcpath id="010" x="1485.0" y="1976.0" curvePoint="false"/>
 <arcpath id="011" x="1485.0" y="1922.0" curvePoint="false"/>
 <arcpath id="012" x="1485.0" y="1866.0" curvePoint="false"/>
 <arcpath id="013" x="1485.0" y="1812.0" curvePoint="false"/>
 <arcpath id="014" x="1105.0" y="1756.0" curvePoint="false"/>
 <arcpath id="015" x="1105.0" y="1702.0" curvePoint="false"/>
 <arcpath id="016" x="1105.0" y="1646.0" curvePoint="false"/>
 <arcpath id="017" x="1105.0" y="1592.0" curvePoint="false"/>
 <arcpath id="018" x="1105.0" y="1536.0" curvePoint="false"/>
 <arcpath id="019" x="1105.0" y="1482.0" curvePoint="false"/>
 <arcpath id="020" x="1105.0" y="1426.0" curvePoint="false"/>
 <arcpath id="021" x="1105.0" y="1372.0" curvePoint="false"/>
 <arcpath id="022" x="5516.0" y="1316.0" curvePoint="false"/>
 <arcpath id="023" x="5522.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.exit" source="BallInterception.loop" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15448.0" y="3485.0" curvePoint="false"/>
 <arcpath id="001" x="15445.0" y="3516.0" curvePoint="false"/>
 <arcpath id="002" x="15251.0" y="3572.0" curvePoint="false"/>
 <arcpath id="003" x="15248.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.loop.exit" source="GKHasBall" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2623.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2620.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="2485.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="2485.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="2485.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="2485.0" y="3186.0" curvePoint="false"/>
 <arcpath id="006" x="2485.0" y="3242.0" curvePoint="false"/>
 <arcpath id="007" x="2485.0" y="3296.0" curvePoint="false"/>
 <arcpath id="008" x="2485.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="2485.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="2485.0" y="3462.0" curvePoint="false"/>
 <arcpath id="011" x="2485.0" y="3516.0" curvePoint="false"/>
 <arcpath id="012" x="15245.0" y="3572.0" curvePoint="false"/>
 <arcpath id="013" x="15248.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to BallInterception.end" source="BallInterception.loop.exit" target="BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15248.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="15248.0" y="3626.0" curvePoint="false"/>
 <arcpath id="002" x="15248.0" y="3682.0" curvePoint="false"/>
 <arcpath id="003" x="15248.0" y="3705.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to GKHasBall" source="BallInterception.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15248.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="15245.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="2485.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="2485.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="2485.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="2485.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="2485.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="2485.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="2485.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="2485.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="2485.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="2485.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="2620.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="2623.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.again" source="BallInterception.loop" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15448.0" y="3485.0" curvePoint="false"/>
 <arcpath id="001" x="15451.0" y="3516.0" curvePoint="false"/>
 <arcpath id="002" x="15988.0" y="3572.0" curvePoint="false"/>
 <arcpath id="003" x="15988.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallInterception.loop.again" source="NOT_GKHasBall" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2734.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2731.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="3985.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="3985.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="3785.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="3785.0" y="3186.0" curvePoint="false"/>
 <arcpath id="006" x="3785.0" y="3242.0" curvePoint="false"/>
 <arcpath id="007" x="3785.0" y="3296.0" curvePoint="false"/>
 <arcpath id="008" x="3785.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="3785.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="3785.0" y="3462.0" curvePoint="false"/>
 <arcpath id="011" x="3785.0" y="3516.0" curvePoint="false"/>
 <arcpath id="012" x="15982.0" y="3572.0" curvePoint="false"/>
 <arcpath id="013" x="15988.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to BallInterception.begin" source="BallInterception.loop.again" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15988.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="15994.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="18210.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="18210.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="18210.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="18210.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="18210.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="18210.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="18210.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="18210.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="18210.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="18210.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="18210.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="18210.0" y="2912.0" curvePoint="false"/>
 <arcpath id="014" x="18210.0" y="2856.0" curvePoint="false"/>
 <arcpath id="015" x="18210.0" y="2802.0" curvePoint="false"/>
 <arcpath id="016" x="18210.0" y="2746.0" curvePoint="false"/>
 <arcpath id="017" x="18210.0" y="2692.0" curvePoint="false"/>
 <arcpath id="018" x="18210.0" y="2636.0" curvePoint="false"/>
 <arcpath id="019" x="18210.0" y="2582.0" curvePoint="false"/>
 <arcpath id="020" x="18210.0" y="2526.0" curvePoint="false"/>
 <arcpath id="021" x="18210.0" y="2472.0" curvePoint="false"/>
 <arcpath id="022" x="18210.0" y="2416.0" curvePoint="false"/>
 <arcpath id="023" x="18210.0" y="2362.0" curvePoint="false"/>
 <arcpath id="024" x="18210.0" y="2306.0" curvePoint="false"/>
 <arcpath id="025" x="18210.0" y="2252.0" curvePoint="false"/>
 <arcpath id="026" x="18210.0" y="2196.0" curvePoint="false"/>
 <arcpath id="027" x="18210.0" y="2142.0" curvePoint="false"/>
 <arcpath id="028" x="18210.0" y="2086.0" curvePoint="false"/>
 <arcpath id="029" x="18210.0" y="2032.0" curvePoint="false"/>
 <arcpath id="030" x="18210.0" y="1976.0" curvePoint="false"/>
 <arcpath id="031" x="18210.0" y="1922.0" curvePoint="false"/>
 <arcpath id="032" x="18210.0" y="1866.0" curvePoint="false"/>
 <arcpath id="033" x="18210.0" y="1812.0" curvePoint="false"/>
 <arcpath id="034" x="18210.0" y="1756.0" curvePoint="false"/>
 <arcpath id="035" x="18210.0" y="1702.0" curvePoint="false"/>
 <arcpath id="036" x="18210.0" y="1646.0" curvePoint="false"/>
 <arcpath id="037" x="18210.0" y="1592.0" curvePoint="false"/>
 <arcpath id="038" x="18210.0" y="1536.0" curvePoint="false"/>
 <arcpath id="039" x="18210.0" y="1482.0" curvePoint="false"/>
 <arcpath id="040" x="18210.0" y="1426.0" curvePoint="false"/>
 <arcpath id="041" x="18210.0" y="1372.0" curvePoint="false"/>
 <arcpath id="042" x="18210.0" y="1316.0" curvePoint="false"/>
 <arcpath id="043" x="18210.0" y="1262.0" curvePoint="false"/>
 <arcpath id="044" x="18210.0" y="1206.0" curvePoint="false"/>
 <arcpath id="045" x="18210.0" y="1152.0" curvePoint="false"/>
 <arcpath id="046" x="15637.0" y="1096.0" curvePoint="false"/>
 <arcpath id="047" x="15628.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to NOT_GKHasBall" source="BallInterception.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15988.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="15982.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="3785.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="3785.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="3785.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="3785.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="3785.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="3785.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="3785.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="3785.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="3985.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="3985.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="2731.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="2734.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.end to BallInterception.finish" source="BallInterception.end" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15248.0" y="3705.0" curvePoint="false"/>
 <arcpath id="001" x="15248.0" y="3736.0" curvePoint="false"/>
 <arcpath id="002" x="15245.0" y="3792.0" curvePoint="false"/>
 <arcpath id="003" x="15248.0" y="3815.0" curvePoint="false"/>
</arc>
<arc id="task.BallInterception to BallInterception.finish" source="task.BallInterception" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12948.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="12948.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="12930.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="12930.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="12930.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="12930.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="12930.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="12930.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="12930.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="12930.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="12930.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="12930.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="12930.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="12930.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="12930.0" y="1812.0" curvePoint="false"/>
 <arcpath id="015" x="12930.0" y="1866.0" curvePoint="false"/>
 <arcpath id="016" x="12930.0" y="1922.0" curvePoint="false"/>
 <arcpath id="017" x="12930.0" y="1976.0" curvePoint="false"/>
 <arcpath id="018" x="13490.0" y="2032.0" curvePoint="false"/>
 <arcpath id="019" x="13490.0" y="2086.0" curvePoint="false"/>
 <arcpath id="020" x="13490.0" y="2142.0" curvePoint="false"/>
 <arcpath id="021" x="13490.0" y="2196.0" curvePoint="false"/>
 <arcpath id="022" x="13490.0" y="2252.0" curvePoint="false"/>
 <arcpath id="023" x="13490.0" y="2306.0" curvePoint="false"/>
 <arcpath id="024" x="13490.0" y="2362.0" curvePoint="false"/>
 <arcpath id="025" x="13490.0" y="2416.0" curvePoint="false"/>
 <arcpath id="026" x="13490.0" y="2472.0" curvePoint="false"/>
 <arcpath id="027" x="13490.0" y="2526.0" curvePoint="false"/>
 <arcpath id="028" x="13490.0" y="2582.0" curvePoint="false"/>
 <arcpath id="029" x="13490.0" y="2636.0" curvePoint="false"/>
 <arcpath id="030" x="13490.0" y="2692.0" curvePoint="false"/>
 <arcpath id="031" x="13490.0" y="2746.0" curvePoint="false"/>
 <arcpath id="032" x="13490.0" y="2802.0" curvePoint="false"/>
 <arcpath id="033" x="13490.0" y="2856.0" curvePoint="false"/>
 <arcpath id="034" x="14890.0" y="2912.0" curvePoint="false"/>
 <arcpath id="035" x="14890.0" y="2966.0" curvePoint="false"/>
 <arcpath id="036" x="15014.0" y="3022.0" curvePoint="false"/>
 <arcpath id="037" x="15014.0" y="3076.0" curvePoint="false"/>
 <arcpath id="038" x="14990.0" y="3132.0" curvePoint="false"/>
 <arcpath id="039" x="14990.0" y="3186.0" curvePoint="false"/>
 <arcpath id="040" x="14990.0" y="3242.0" curvePoint="false"/>
 <arcpath id="041" x="14990.0" y="3296.0" curvePoint="false"/>
 <arcpath id="042" x="14990.0" y="3352.0" curvePoint="false"/>
 <arcpath id="043" x="14990.0" y="3406.0" curvePoint="false"/>
 <arcpath id="044" x="14990.0" y="3462.0" curvePoint="false"/>
 <arcpath id="045" x="14990.0" y="3516.0" curvePoint="false"/>
 <arcpath id="046" x="15460.0" y="3572.0" curvePoint="false"/>
 <arcpath id="047" x="15460.0" y="3626.0" curvePoint="false"/>
 <arcpath id="048" x="15418.0" y="3682.0" curvePoint="false"/>
 <arcpath id="049" x="15418.0" y="3736.0" curvePoint="false"/>
 <arcpath id="050" x="15251.0" y="3792.0" curvePoint="false"/>
 <arcpath id="051" x="15248.0" y="3815.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.finish to GKDefend.end" source="BallInterception.finish" target="GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15248.0" y="3815.0" curvePoint="false"/>
 <arcpath id="001" x="15248.0" y="3846.0" curvePoint="false"/>
 <arcpath id="002" x="15191.0" y="3902.0" curvePoint="false"/>
 <arcpath id="003" x="15188.0" y="3925.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.begin to GKDefend.when.NOT_GKSeeBall" source="GKDefend.begin" target="GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15568.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="15571.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="15708.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="15708.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKSeeBall to GKDefend.when.NOT_GKSeeBall" source="NOT_GKSeeBall" target="GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4600.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4600.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="18190.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="18190.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="18190.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="18190.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="18190.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="18190.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="18190.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="18190.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="18190.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="18190.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="18190.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="18190.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="18190.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="18190.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="18190.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="18190.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="18190.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="18190.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="18190.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="18190.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="16990.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="16990.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="17230.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="17230.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="17530.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="17530.0" y="1152.0" curvePoint="false"/>
 <arcpath id="028" x="17530.0" y="1096.0" curvePoint="false"/>
 <arcpath id="029" x="17530.0" y="1042.0" curvePoint="false"/>
 <arcpath id="030" x="17530.0" y="986.0" curvePoint="false"/>
 <arcpath id="031" x="17530.0" y="932.0" curvePoint="false"/>
 <arcpath id="032" x="17530.0" y="876.0" curvePoint="false"/>
 <arcpath id="033" x="17530.0" y="822.0" curvePoint="false"/>
 <arcpath id="034" x="15711.0" y="766.0" curvePoint="false"/>
 <arcpath id="035" x="15708.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.NOT_GKSeeBall to GKDefend.when.NOT_GKSeeBall.held" source="GKDefend.when.NOT_GKSeeBall" target="GKDefend.when.NOT_GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15708.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="15705.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="15602.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="15602.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.NOT_GKSeeBall to NOT_GKSeeBall" source="GKDefend.when.NOT_GKSeeBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15708.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="15711.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="17530.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="17530.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="17530.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="17530.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="17530.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="17530.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="17530.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="17530.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="17230.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="17230.0" y="1316.0" curvePoint="false"/>
 <arcpath id="012" x="16990.0" y="1372.0" curvePoint="false"/>
 <arcpath id="013" x="16990.0" y="1426.0" curvePoint="false"/>
 <arcpath id="014" x="18190.0" y="1482.0" curvePoint="false"/>
 <arcpath id="015" x="18190.0" y="1536.0" curvePoint="false"/>
 <arcpath id="016" x="18190.0" y="1592.0" curvePoint="false"/>
 <arcpath id="017" x="18190.0" y="1646.0" curvePoint="false"/>
 <arcpath id="018" x="18190.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="18190.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="18190.0" y="1812.0" curvePoint="false"/>
 <arcpath id="021" x="18190.0" y="1866.0" curvePoint="false"/>
 <arcpath id="022" x="18190.0" y="1922.0" curvePoint="false"/>
 <arcpath id="023" x="18190.0" y="1976.0" curvePoint="false"/>
 <arcpath id="024" x="18190.0" y="2032.0" curvePoint="false"/>
 <arcpath id="025" x="18190.0" y="2086.0" curvePoint="false"/>
 <arcpath id="026" x="18190.0" y="2142.0" curvePoint="false"/>
 <arcpath id="027" x="18190.0" y="2196.0" curvePoint="false"/>
 <arcpath id="028" x="18190.0" y="2252.0" curvePoint="false"/>
 <arcpath id="029" x="18190.0" y="2306.0" curvePoint="false"/>
 <arcpath id="030" x="18190.0" y="2362.0" curvePoint="false"/>
 <arcpath id="031" x="18190.0" y="2416.0" curvePoint="false"/>
 <arcpath id="032" x="18190.0" y="2472.0" curvePoint="false"/>
 <arcpath id="033" x="18190.0" y="2526.0" curvePoint="false"/>
 <arcpath id="034" x="4600.0" y="2582.0" curvePoint="false"/>
 <arcpath id="035" x="4600.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.NOT_GKSeeBall.held to GKDefend.start.Go2HomePosition" source="GKDefend.when.NOT_GKSeeBall.held" target="GKDefend.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15602.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="15602.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="15616.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="15616.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.start.Go2HomePosition to action.Go2HomePosition" source="GKDefend.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15616.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="15619.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="14710.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="14710.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="14710.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="14710.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="14970.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="14970.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="15780.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="15780.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="16024.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="16024.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="15696.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="15696.0" y="1646.0" curvePoint="false"/>
 <arcpath id="014" x="15425.0" y="1702.0" curvePoint="false"/>
 <arcpath id="015" x="15425.0" y="1756.0" curvePoint="false"/>
 <arcpath id="016" x="15425.0" y="1764.0" curvePoint="false"/>
 <arcpath id="017" x="14728.0" y="1764.0" curvePoint="false"/>
 <arcpath id="018" x="14728.0" y="1812.0" curvePoint="false"/>
 <arcpath id="019" x="14728.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.start.Go2HomePosition to GKDefend.Go2HomePosition.running" source="GKDefend.start.Go2HomePosition" target="GKDefend.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15616.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="15613.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="13308.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="13308.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to GKDefend.stop.Go2HomePosition" source="action.Go2HomePosition" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14728.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="14725.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="14391.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="14388.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.Go2HomePosition.running to GKDefend.stop.Go2HomePosition" source="GKDefend.Go2HomePosition.running" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13308.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="13308.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="13290.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="13290.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="13290.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="13290.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="13770.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="13770.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="13770.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="13770.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="13770.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="13770.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="13770.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="13770.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="14370.0" y="1812.0" curvePoint="false"/>
 <arcpath id="015" x="14370.0" y="1866.0" curvePoint="false"/>
 <arcpath id="016" x="14385.0" y="1922.0" curvePoint="false"/>
 <arcpath id="017" x="14388.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to GKDefend.stop.Go2HomePosition" source="GKInPosition" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3163.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3160.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="14385.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="14388.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.stop.Go2HomePosition to GKDefend.end" source="GKDefend.stop.Go2HomePosition" target="GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14388.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="14391.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="13430.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="13430.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="13430.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="13430.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="13430.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="13430.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="13430.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="13430.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="13430.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="13430.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="13430.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="13430.0" y="2636.0" curvePoint="false"/>
 <arcpath id="014" x="13430.0" y="2692.0" curvePoint="false"/>
 <arcpath id="015" x="13430.0" y="2746.0" curvePoint="false"/>
 <arcpath id="016" x="13430.0" y="2802.0" curvePoint="false"/>
 <arcpath id="017" x="13430.0" y="2856.0" curvePoint="false"/>
 <arcpath id="018" x="14830.0" y="2912.0" curvePoint="false"/>
 <arcpath id="019" x="14830.0" y="2966.0" curvePoint="false"/>
 <arcpath id="020" x="15004.0" y="3022.0" curvePoint="false"/>
 <arcpath id="021" x="15004.0" y="3076.0" curvePoint="false"/>
 <arcpath id="022" x="14830.0" y="3132.0" curvePoint="false"/>
 <arcpath id="023" x="14830.0" y="3186.0" curvePoint="false"/>
 <arcpath id="024" x="14830.0" y="3242.0" curvePoint="false"/>
 <arcpath id="025" x="14830.0" y="3296.0" curvePoint="false"/>
 <arcpath id="026" x="14830.0" y="3352.0" curvePoint="false"/>
 <arcpath id="027" x="14830.0" y="3406.0" curvePoint="false"/>
 <arcpath id="028" x="14830.0" y="3462.0" curvePoint="false"/>
 <arcpath id="029" x="14830.0" y="3516.0" curvePoint="false"/>
 <arcpath id="030" x="14830.0" y="3572.0" curvePoint="false"/>
 <arcpath id="031" x="14830.0" y="3626.0" curvePoint="false"/>
 <arcpath id="032" x="14830.0" y="3682.0" curvePoint="false"/>
 <arcpath id="033" x="14830.0" y="3736.0" curvePoint="false"/>
 <arcpath id="034" x="14830.0" y="3792.0" curvePoint="false"/>
 <arcpath id="035" x="14830.0" y="3846.0" curvePoint="false"/>
 <arcpath id="036" x="15185.0" y="3902.0" curvePoint="false"/>
 <arcpath id="037" x="15188.0" y="3925.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.stop.Go2HomePosition to GKInPosition" source="GKDefend.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14388.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="14385.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="3160.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="3163.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.end to GKDefend.finish" source="GKDefend.end" target="GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15188.0" y="3925.0" curvePoint="false"/>
 <arcpath id="001" x="15188.0" y="3956.0" curvePoint="false"/>
 <arcpath id="002" x="15151.0" y="4012.0" curvePoint="false"/>
 <arcpath id="003" x="15148.0" y="4035.0" curvePoint="false"/>
</arc>
<arc id="task.GKDefend to GKDefend.finish" source="task.GKDefend" target="GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12919.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="12919.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="12750.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="12750.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="12750.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="12750.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="12750.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="12750.0" y="986.0" curvePoint="false"/>
 <arcpath id="008" x="12750.0" y="1042.0" curvePoint="false"/>
 <arcpath id="009" x="12750.0" y="1096.0" curvePoint="false"/>
 <arcpath id="010" x="12750.0" y="1152.0" curvePoint="false"/>
 <arcpath id="011" x="12750.0" y="1206.0" curvePoint="false"/>
 <arcpath id="012" x="12750.0" y="1262.0" curvePoint="false"/>
 <arcpath id="013" x="12750.0" y="1316.0" curvePoint="false"/>
 <arcpath id="014" x="12750.0" y="1372.0" curvePoint="false"/>
 <arcpath id="015" x="12750.0" y="1426.0" curvePoint="false"/>
 <arcpath id="016" x="12750.0" y="1482.0" curvePoint="false"/>
 <arcpath id="017" x="12750.0" y="1536.0" curvePoint="false"/>
 <arcpath id="018" x="12750.0" y="1592.0" curvePoint="false"/>
 <arcpath id="019" x="12750.0" y="1646.0" curvePoint="false"/>
 <arcpath id="020" x="12750.0" y="1702.0" curvePoint="false"/>
 <arcpath id="021" x="12750.0" y="1756.0" curvePoint="false"/>
 <arcpath id="022" x="12750.0" y="1812.0" curvePoint="false"/>
 <arcpath id="023" x="12750.0" y="1866.0" curvePoint="false"/>
 <arcpath id="024" x="12750.0" y="1922.0" curvePoint="false"/>
 <arcpath id="025" x="12750.0" y="1976.0" curvePoint="false"/>
 <arcpath id="026" x="12750.0" y="2032.0" curvePoint="false"/>
 <arcpath id="027" x="12750.0" y="2086.0" curvePoint="false"/>
 <arcpath id="028" x="12750.0" y="2142.0" curvePoint="false"/>
 <arcpath id="029" x="12750.0" y="2196.0" curvePoint="false"/>
 <arcpath id="030" x="12750.0" y="2252.0" curvePoint="false"/>
 <arcpath id="031" x="12750.0" y="2306.0" curvePoint="false"/>
 <arcpath id="032" x="12750.0" y="2362.0" curvePoint="false"/>
 <arcpath id="033" x="12750.0" y="2416.0" curvePoint="false"/>
 <arcpath id="034" x="12750.0" y="2472.0" curvePoint="false"/>
 <arcpath id="035" x="12750.0" y="2526.0" curvePoint="false"/>
 <arcpath id="036" x="12750.0" y="2582.0" curvePoint="false"/>
 <arcpath id="037" x="12750.0" y="2636.0" curvePoint="false"/>
 <arcpath id="038" x="12750.0" y="2692.0" curvePoint="false"/>
 <arcpath id="039" x="12750.0" y="2746.0" curvePoint="false"/>
 <arcpath id="040" x="12750.0" y="2802.0" curvePoint="false"/>
 <arcpath id="041" x="12750.0" y="2856.0" curvePoint="false"/>
 <arcpath id="042" x="14790.0" y="2912.0" curvePoint="false"/>
 <arcpath id="043" x="14790.0" y="2966.0" curvePoint="false"/>
 <arcpath id="044" x="14994.0" y="3022.0" curvePoint="false"/>
 <arcpath id="045" x="14994.0" y="3076.0" curvePoint="false"/>
 <arcpath id="046" x="14790.0" y="3132.0" curvePoint="false"/>
 <arcpath id="047" x="14790.0" y="3186.0" curvePoint="false"/>
 <arcpath id="048" x="14790.0" y="3242.0" curvePoint="false"/>
 <arcpath id="049" x="14790.0" y="3296.0" curvePoint="false"/>
 <arcpath id="050" x="14790.0" y="3352.0" curvePoint="false"/>
 <arcpath id="051" x="14790.0" y="3406.0" curvePoint="false"/>
 <arcpath id="052" x="14790.0" y="3462.0" curvePoint="false"/>
 <arcpath id="053" x="14790.0" y="3516.0" curvePoint="false"/>
 <arcpath id="054" x="14790.0" y="3572.0" curvePoint="false"/>
 <arcpath id="055" x="14790.0" y="3626.0" curvePoint="false"/>
 <arcpath id="056" x="14790.0" y="3682.0" curvePoint="false"/>
 <arcpath id="057" x="14790.0" y="3736.0" curvePoint="false"/>
 <arcpath id="058" x="14790.0" y="3792.0" curvePoint="false"/>
 <arcpath id="059" x="14790.0" y="3846.0" curvePoint="false"/>
 <arcpath id="060" x="14790.0" y="3902.0" curvePoint="false"/>
 <arcpath id="061" x="14790.0" y="3956.0" curvePoint="false"/>
 <arcpath id="062" x="15145.0" y="4012.0" curvePoint="false"/>
 <arcpath id="063" x="15148.0" y="4035.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.finish to GKTask.loop" source="GKDefend.finish" target="GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15148.0" y="4035.0" curvePoint="false"/>
 <arcpath id="001" x="15148.0" y="4066.0" curvePoint="false"/>
 <arcpath id="002" x="12751.0" y="4122.0" curvePoint="false"/>
 <arcpath id="003" x="12748.0" y="4145.0" curvePoint="false"/>
</arc>
<arc id="GKTask.begin to GKTask.when.GKHasBall" source="GKTask.begin" target="GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15528.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="15522.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="15370.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="15370.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="15448.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="15448.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to GKTask.when.GKHasBall" source="GKHasBall" target="GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2623.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2625.4" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="14610.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="14610.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="14610.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="14610.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="13670.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="13670.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="13670.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="13670.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="13670.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="13670.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="13670.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="13670.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="13670.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="13670.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="13670.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="13670.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="13070.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="13070.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="13070.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="13070.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="13070.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="13070.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="13070.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="13070.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="13070.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="13070.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="13070.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="13070.0" y="1372.0" curvePoint="false"/>
 <arcpath id="030" x="13070.0" y="1316.0" curvePoint="false"/>
 <arcpath id="031" x="13070.0" y="1262.0" curvePoint="false"/>
 <arcpath id="032" x="13070.0" y="1206.0" curvePoint="false"/>
 <arcpath id="033" x="13070.0" y="1152.0" curvePoint="false"/>
 <arcpath id="034" x="13125.0" y="1096.0" curvePoint="false"/>
 <arcpath id="035" x="13125.0" y="1042.0" curvePoint="false"/>
 <arcpath id="036" x="12830.0" y="986.0" curvePoint="false"/>
 <arcpath id="037" x="12830.0" y="932.0" curvePoint="false"/>
 <arcpath id="038" x="12830.0" y="876.0" curvePoint="false"/>
 <arcpath id="039" x="12830.0" y="822.0" curvePoint="false"/>
 <arcpath id="040" x="12830.0" y="766.0" curvePoint="false"/>
 <arcpath id="041" x="12830.0" y="712.0" curvePoint="false"/>
 <arcpath id="042" x="13040.0" y="656.0" curvePoint="false"/>
 <arcpath id="043" x="13040.0" y="602.0" curvePoint="false"/>
 <arcpath id="044" x="13870.0" y="546.0" curvePoint="false"/>
 <arcpath id="045" x="13870.0" y="492.0" curvePoint="false"/>
 <arcpath id="046" x="13800.0" y="436.0" curvePoint="false"/>
 <arcpath id="047" x="13800.0" y="382.0" curvePoint="false"/>
 <arcpath id="048" x="15451.0" y="326.0" curvePoint="false"/>
 <arcpath id="049" x="15448.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.GKHasBall to GKTask.when.GKHasBall.held" source="GKTask.when.GKHasBall" target="GKTask.when.GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15448.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="15445.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="13588.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="13588.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.GKHasBall to GKHasBall" source="GKTask.when.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15448.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="15451.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="13800.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="13800.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="13870.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="13870.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="13040.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="13040.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="12830.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="12830.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="12830.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="12830.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="12830.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="12830.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="13125.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="13125.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="13070.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="13070.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="13070.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="13070.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="13070.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="13070.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="13070.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="13070.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="13070.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="13070.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="13070.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="13070.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="13070.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="13070.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="13070.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="13070.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="13670.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="13670.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="13670.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="13670.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="13670.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="13670.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="13670.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="13670.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="13670.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="13670.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="13670.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="13670.0" y="2636.0" curvePoint="false"/>
 <arcpath id="044" x="14610.0" y="2692.0" curvePoint="false"/>
 <arcpath id="045" x="14610.0" y="2746.0" curvePoint="false"/>
 <arcpath id="046" x="14610.0" y="2802.0" curvePoint="false"/>
 <arcpath id="047" x="14610.0" y="2856.0" curvePoint="false"/>
 <arcpath id="048" x="2625.4" y="2912.0" curvePoint="false"/>
 <arcpath id="049" x="2623.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.GKHasBall.held to GKTask.call.DistributeBall2Teammates" source="GKTask.when.GKHasBall.held" target="GKTask.call.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13588.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="13588.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="13588.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="13588.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.DistributeBall2Teammates to task.DistributeBall2Teammates" source="GKTask.call.DistributeBall2Teammates" target="task.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13588.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="13585.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="12668.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="12668.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.DistributeBall2Teammates to DistributeBall2Teammates.begin" source="GKTask.call.DistributeBall2Teammates" target="DistributeBall2Teammates.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13588.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="13591.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="13708.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="13708.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.begin to DistributeBall2Teammates.start.KickBall" source="DistributeBall2Teammates.begin" target="DistributeBall2Teammates.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13708.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="13708.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="13708.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="13708.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.start.KickBall to action.KickBall" source="DistributeBall2Teammates.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13708.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="13711.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="15574.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="15574.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="15588.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="15588.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="13562.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="13562.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="13490.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="13490.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="13490.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="13490.0" y="1316.0" curvePoint="false"/>
 <arcpath id="012" x="13970.0" y="1372.0" curvePoint="false"/>
 <arcpath id="013" x="13970.0" y="1426.0" curvePoint="false"/>
 <arcpath id="014" x="13970.0" y="1482.0" curvePoint="false"/>
 <arcpath id="015" x="13970.0" y="1536.0" curvePoint="false"/>
 <arcpath id="016" x="14305.0" y="1592.0" curvePoint="false"/>
 <arcpath id="017" x="14305.0" y="1646.0" curvePoint="false"/>
 <arcpath id="018" x="14364.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="14364.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="14410.0" y="1812.0" curvePoint="false"/>
 <arcpath id="021" x="14410.0" y="1866.0" curvePoint="false"/>
 <arcpath id="022" x="14621.0" y="1922.0" curvePoint="false"/>
 <arcpath id="023" x="14621.0" y="1976.0" curvePoint="false"/>
 <arcpath id="024" x="14990.0" y="2032.0" curvePoint="false"/>
 <arcpath id="025" x="14990.0" y="2086.0" curvePoint="false"/>
 <arcpath id="026" x="15182.0" y="2142.0" curvePoint="false"/>
 <arcpath id="027" x="15182.0" y="2196.0" curvePoint="false"/>
 <arcpath id="028" x="14676.0" y="2252.0" curvePoint="false"/>
 <arcpath id="029" x="14676.0" y="2306.0" curvePoint="false"/>
 <arcpath id="030" x="14957.0" y="2362.0" curvePoint="false"/>
 <arcpath id="031" x="14957.0" y="2416.0" curvePoint="false"/>
 <arcpath id="032" x="14921.0" y="2472.0" curvePoint="false"/>
 <arcpath id="033" x="14921.0" y="2526.0" curvePoint="false"/>
 <arcpath id="034" x="15150.0" y="2582.0" curvePoint="false"/>
 <arcpath id="035" x="15150.0" y="2636.0" curvePoint="false"/>
 <arcpath id="036" x="15782.0" y="2692.0" curvePoint="false"/>
 <arcpath id="037" x="15785.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.start.KickBall to DistributeBall2Teammates.KickBall.running" source="DistributeBall2Teammates.start.KickBall" target="DistributeBall2Teammates.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13708.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="13705.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="12928.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="12928.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to DistributeBall2Teammates.stop.KickBall" source="action.KickBall" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15785.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="15785.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="15721.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="15718.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.KickBall.running to DistributeBall2Teammates.stop.KickBall" source="DistributeBall2Teammates.KickBall.running" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12928.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="12928.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="12910.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="12910.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="13250.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="13250.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="13250.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="13250.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="13250.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="13250.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="13730.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="13730.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="13730.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="13730.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="13730.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="13730.0" y="1646.0" curvePoint="false"/>
 <arcpath id="016" x="13730.0" y="1702.0" curvePoint="false"/>
 <arcpath id="017" x="13730.0" y="1756.0" curvePoint="false"/>
 <arcpath id="018" x="14190.0" y="1812.0" curvePoint="false"/>
 <arcpath id="019" x="14190.0" y="1866.0" curvePoint="false"/>
 <arcpath id="020" x="14190.0" y="1922.0" curvePoint="false"/>
 <arcpath id="021" x="14190.0" y="1976.0" curvePoint="false"/>
 <arcpath id="022" x="14450.0" y="2032.0" curvePoint="false"/>
 <arcpath id="023" x="14450.0" y="2086.0" curvePoint="false"/>
 <arcpath id="024" x="14450.0" y="2142.0" curvePoint="false"/>
 <arcpath id="025" x="14450.0" y="2196.0" curvePoint="false"/>
 <arcpath id="026" x="14666.0" y="2252.0" curvePoint="false"/>
 <arcpath id="027" x="14666.0" y="2306.0" curvePoint="false"/>
 <arcpath id="028" x="14947.0" y="2362.0" curvePoint="false"/>
 <arcpath id="029" x="14947.0" y="2416.0" curvePoint="false"/>
 <arcpath id="030" x="14911.0" y="2472.0" curvePoint="false"/>
 <arcpath id="031" x="14911.0" y="2526.0" curvePoint="false"/>
 <arcpath id="032" x="14590.0" y="2582.0" curvePoint="false"/>
 <arcpath id="033" x="14590.0" y="2636.0" curvePoint="false"/>
 <arcpath id="034" x="15430.0" y="2692.0" curvePoint="false"/>
 <arcpath id="035" x="15430.0" y="2746.0" curvePoint="false"/>
 <arcpath id="036" x="15715.0" y="2802.0" curvePoint="false"/>
 <arcpath id="037" x="15718.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to DistributeBall2Teammates.stop.KickBall" source="NOT_GKHasBall" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2734.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2744.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="2744.0" y="2880.0" curvePoint="false"/>
 <arcpath id="003" x="15715.0" y="2880.0" curvePoint="false"/>
 <arcpath id="004" x="15715.0" y="2856.0" curvePoint="false"/>
 <arcpath id="005" x="15718.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.stop.KickBall to DistributeBall2Teammates.end" source="DistributeBall2Teammates.stop.KickBall" target="DistributeBall2Teammates.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15718.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="15721.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="14750.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="14750.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="14768.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="14768.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.stop.KickBall to NOT_GKHasBall" source="DistributeBall2Teammates.stop.KickBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15718.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="15715.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="15715.0" y="2880.0" curvePoint="false"/>
 <arcpath id="003" x="2744.0" y="2880.0" curvePoint="false"/>
 <arcpath id="004" x="2744.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="2734.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.end to DistributeBall2Teammates.finish" source="DistributeBall2Teammates.end" target="DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14768.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="14768.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="12751.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="12748.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="task.DistributeBall2Teammates to DistributeBall2Teammates.finish" source="task.DistributeBall2Teammates" target="DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12668.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="12668.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="12650.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="12650.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="12650.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="12650.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="12650.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="12650.0" y="986.0" curvePoint="false"/>
 <arcpath id="008" x="12650.0" y="1042.0" curvePoint="false"/>
 <arcpath id="009" x="12650.0" y="1096.0" curvePoint="false"/>
 <arcpath id="010" x="12650.0" y="1152.0" curvePoint="false"/>
 <arcpath id="011" x="12650.0" y="1206.0" curvePoint="false"/>
 <arcpath id="012" x="12650.0" y="1262.0" curvePoint="false"/>
 <arcpath id="013" x="12650.0" y="1316.0" curvePoint="false"/>
 <arcpath id="014" x="12650.0" y="1372.0" curvePoint="false"/>
 <arcpath id="015" x="12650.0" y="1426.0" curvePoint="false"/>
 <arcpath id="016" x="12650.0" y="1482.0" curvePoint="false"/>
 <arcpath id="017" x="12650.0" y="1536.0" curvePoint="false"/>
 <arcpath id="018" x="12650.0" y="1592.0" curvePoint="false"/>
 <arcpath id="019" x="12650.0" y="1646.0" curvePoint="false"/>
 <arcpath id="020" x="12650.0" y="1702.0" curvePoint="false"/>
 <arcpath id="021" x="12650.0" y="1756.0" curvePoint="false"/>
 <arcpath id="022" x="12650.0" y="1812.0" curvePoint="false"/>
 <arcpath id="023" x="12650.0" y="1866.0" curvePoint="false"/>
 <arcpath id="024" x="12650.0" y="1922.0" curvePoint="false"/>
 <arcpath id="025" x="12650.0" y="1976.0" curvePoint="false"/>
 <arcpath id="026" x="12650.0" y="2032.0" curvePoint="false"/>
 <arcpath id="027" x="12650.0" y="2086.0" curvePoint="false"/>
 <arcpath id="028" x="12650.0" y="2142.0" curvePoint="false"/>
 <arcpath id="029" x="12650.0" y="2196.0" curvePoint="false"/>
 <arcpath id="030" x="12650.0" y="2252.0" curvePoint="false"/>
 <arcpath id="031" x="12650.0" y="2306.0" curvePoint="false"/>
 <arcpath id="032" x="12650.0" y="2362.0" curvePoint="false"/>
 <arcpath id="033" x="12650.0" y="2416.0" curvePoint="false"/>
 <arcpath id="034" x="12650.0" y="2472.0" curvePoint="false"/>
 <arcpath id="035" x="12650.0" y="2526.0" curvePoint="false"/>
 <arcpath id="036" x="12650.0" y="2582.0" curvePoint="false"/>
 <arcpath id="037" x="12650.0" y="2636.0" curvePoint="false"/>
 <arcpath id="038" x="12650.0" y="2692.0" curvePoint="false"/>
 <arcpath id="039" x="12650.0" y="2746.0" curvePoint="false"/>
 <arcpath id="040" x="12650.0" y="2802.0" curvePoint="false"/>
 <arcpath id="041" x="12650.0" y="2856.0" curvePoint="false"/>
 <arcpath id="042" x="12650.0" y="2912.0" curvePoint="false"/>
 <arcpath id="043" x="12650.0" y="2966.0" curvePoint="false"/>
 <arcpath id="044" x="12650.0" y="3022.0" curvePoint="false"/>
 <arcpath id="045" x="12650.0" y="3076.0" curvePoint="false"/>
 <arcpath id="046" x="12745.0" y="3132.0" curvePoint="false"/>
 <arcpath id="047" x="12748.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.finish to GKTask.loop" source="DistributeBall2Teammates.finish" target="GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12748.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="12748.0" y="3186.0" curvePoint="false"/>
 <arcpath id="002" x="12730.0" y="3242.0" curvePoint="false"/>
 <arcpath id="003" x="12730.0" y="3296.0" curvePoint="false"/>
 <arcpath id="004" x="12730.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="12730.0" y="3406.0" curvePoint="false"/>
 <arcpath id="006" x="12730.0" y="3462.0" curvePoint="false"/>
 <arcpath id="007" x="12730.0" y="3516.0" curvePoint="false"/>
 <arcpath id="008" x="12730.0" y="3572.0" curvePoint="false"/>
 <arcpath id="009" x="12730.0" y="3626.0" curvePoint="false"/>
 <arcpath id="010" x="12730.0" y="3682.0" curvePoint="false"/>
 <arcpath id="011" x="12730.0" y="3736.0" curvePoint="false"/>
 <arcpath id="012" x="12730.0" y="3792.0" curvePoint="false"/>
 <arcpath id="013" x="12730.0" y="3846.0" curvePoint="false"/>
 <arcpath id="014" x="12730.0" y="3902.0" curvePoint="false"/>
 <arcpath id="015" x="12730.0" y="3956.0" curvePoint="false"/>
 <arcpath id="016" x="12730.0" y="4012.0" curvePoint="false"/>
 <arcpath id="017" x="12730.0" y="4066.0" curvePoint="false"/>
 <arcpath id="018" x="12745.0" y="4122.0" curvePoint="false"/>
 <arcpath id="019" x="12748.0" y="4145.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop to GKTask.loop.exit" source="GKTask.loop" target="GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12748.0" y="4145.0" curvePoint="false"/>
 <arcpath id="001" x="12745.0" y="4176.0" curvePoint="false"/>
 <arcpath id="002" x="12748.0" y="4232.0" curvePoint="false"/>
 <arcpath id="003" x="12748.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="GameOver to GKTask.loop.exit" source="GameOver" target="GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2943.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="2946.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="12745.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="12748.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.exit to GKTask.after.loop" source="GKTask.loop.exit" target="GKTask.after.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12748.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="12751.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="12590.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="12590.0" y="4396.0" curvePoint="false"/>
 <arcpath id="004" x="12608.0" y="4452.0" curvePoint="false"/>
 <arcpath id="005" x="12608.0" y="4475.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.exit to GameOver" source="GKTask.loop.exit" target="GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12748.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="12745.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="2946.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="2943.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop to GKTask.loop.again" source="GKTask.loop" target="GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12748.0" y="4145.0" curvePoint="false"/>
 <arcpath id="001" x="12751.0" y="4176.0" curvePoint="false"/>
 <arcpath id="002" x="15485.0" y="4232.0" curvePoint="false"/>
 <arcpath id="003" x="15488.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="NOT_GameOver to GKTask.loop.again" source="NOT_GameOver" target="GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3047.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="3050.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="15488.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="15488.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.again to GKTask.begin" source="GKTask.loop.again" target="GKTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15488.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="15491.0" y="4232.0" curvePoint="false"/>
 <arcpath id="002" x="18220.0" y="4176.0" curvePoint="false"/>
 <arcpath id="003" x="18220.0" y="4122.0" curvePoint="false"/>
 <arcpath id="004" x="18220.0" y="4066.0" curvePoint="false"/>
 <arcpath id="005" x="18220.0" y="4012.0" curvePoint="false"/>
 <arcpath id="006" x="18220.0" y="3956.0" curvePoint="false"/>
 <arcpath id="007" x="18220.0" y="3902.0" curvePoint="false"/>
 <arcpath id="008" x="18220.0" y="3846.0" curvePoint="false"/>
 <arcpath id="009" x="18220.0" y="3792.0" curvePoint="false"/>
 <arcpath id="010" x="18220.0" y="3736.0" curvePoint="false"/>
 <arcpath id="011" x="18220.0" y="3682.0" curvePoint="false"/>
 <arcpath id="012" x="18220.0" y="3626.0" curvePoint="false"/>
 <arcpath id="013" x="18220.0" y="3572.0" curvePoint="false"/>
 <arcpath id="014" x="18220.0" y="3516.0" curvePoint="false"/>
 <arcpath id="015" x="18220.0" y="3462.0" curvePoint="false"/>
 <arcpath id="016" x="18220.0" y="3406.0" curvePoint="false"/>
 <arcpath id="017" x="18220.0" y="3352.0" curvePoint="false"/>
 <arcpath id="018" x="18220.0" y="3296.0" curvePoint="false"/>
 <arcpath id="019" x="18220.0" y="3242.0" curvePoint="false"/>
 <arcpath id="020" x="18220.0" y="3186.0" curvePoint="false"/>
 <arcpath id="021" x="18220.0" y="3132.0" curvePoint="false"/>
 <arcpath id="022" x="18220.0" y="3076.0" curvePoint="false"/>
 <arcpath id="023" x="18220.0" y="3022.0" curvePoint="false"/>
 <arcpath id="024" x="18220.0" y="2966.0" curvePoint="false"/>
 <arcpath id="025" x="18220.0" y="2912.0" curvePoint="false"/>
 <arcpath id="026" x="18220.0" y="2856.0" curvePoint="false"/>
 <arcpath id="027" x="18220.0" y="2802.0" curvePoint="false"/>
 <arcpath id="028" x="18220.0" y="2746.0" curvePoint="false"/>
 <arcpath id="029" x="18220.0" y="2692.0" curvePoint="false"/>
 <arcpath id="030" x="18220.0" y="2636.0" curvePoint="false"/>
 <arcpath id="031" x="18220.0" y="2582.0" curvePoint="false"/>
 <arcpath id="032" x="18220.0" y="2526.0" curvePoint="false"/>
 <arcpath id="033" x="18220.0" y="2472.0" curvePoint="false"/>
 <arcpath id="034" x="18220.0" y="2416.0" curvePoint="false"/>
 <arcpath id="035" x="18220.0" y="2362.0" curvePoint="false"/>
 <arcpath id="036" x="18220.0" y="2306.0" curvePoint="false"/>
 <arcpath id="037" x="18220.0" y="2252.0" curvePoint="false"/>
 <arcpath id="038" x="18220.0" y="2196.0" curvePoint="false"/>
 <arcpath id="039" x="18220.0" y="2142.0" curvePoint="false"/>
 <arcpath id="040" x="18220.0" y="2086.0" curvePoint="false"/>
 <arcpath id="041" x="18220.0" y="2032.0" curvePoint="false"/>
 <arcpath id="042" x="18220.0" y="1976.0" curvePoint="false"/>
 <arcpath id="043" x="18220.0" y="1922.0" curvePoint="false"/>
 <arcpath id="044" x="18220.0" y="1866.0" curvePoint="false"/>
 <arcpath id="045" x="18220.0" y="1812.0" curvePoint="false"/>
 <arcpath id="046" x="18220.0" y="1756.0" curvePoint="false"/>
 <arcpath id="047" x="18220.0" y="1702.0" curvePoint="false"/>
 <arcpath id="048" x="18220.0" y="1646.0" curvePoint="false"/>
 <arcpath id="049" x="18220.0" y="1592.0" curvePoint="false"/>
 <arcpath id="050" x="18220.0" y="1536.0" curvePoint="false"/>
 <arcpath id="051" x="18220.0" y="1482.0" curvePoint="false"/>
 <arcpath id="052" x="18220.0" y="1426.0" curvePoint="false"/>
 <arcpath id="053" x="18220.0" y="1372.0" curvePoint="false"/>
 <arcpath id="054" x="18220.0" y="1316.0" curvePoint="false"/>
 <arcpath id="055" x="18220.0" y="1262.0" curvePoint="false"/>
 <arcpath id="056" x="18220.0" y="1206.0" curvePoint="false"/>
 <arcpath id="057" x="18220.0" y="1152.0" curvePoint="false"/>
 <arcpath id="058" x="18220.0" y="1096.0" curvePoint="false"/>
 <arcpath id="059" x="18220.0" y="1042.0" curvePoint="false"/>
 <arcpath id="060" x="18220.0" y="986.0" curvePoint="false"/>
 <arcpath id="061" x="18220.0" y="932.0" curvePoint="false"/>
 <arcpath id="062" x="18220.0" y="876.0" curvePoint="false"/>
 <arcpath id="063" x="18220.0" y="822.0" curvePoint="false"/>
 <arcpath id="064" x="18220.0" y="766.0" curvePoint="false"/>
 <arcpath id="065" x="18220.0" y="712.0" curvePoint="false"/>
 <arcpath id="066" x="18220.0" y="656.0" curvePoint="false"/>
 <arcpath id="067" x="18220.0" y="602.0" curvePoint="false"/>
 <arcpath id="068" x="18220.0" y="546.0" curvePoint="false"/>
 <arcpath id="069" x="18220.0" y="492.0" curvePoint="false"/>
 <arcpath id="070" x="18220.0" y="436.0" curvePoint="false"/>
 <arcpath id="071" x="18220.0" y="382.0" curvePoint="false"/>
 <arcpath id="072" x="18220.0" y="326.0" curvePoint="false"/>
 <arcpath id="073" x="18220.0" y="272.0" curvePoint="false"/>
 <arcpath id="074" x="18220.0" y="216.0" curvePoint="false"/>
 <arcpath id="075" x="18220.0" y="162.0" curvePoint="false"/>
 <arcpath id="076" x="15534.0" y="106.0" curvePoint="false"/>
 <arcpath id="077" x="15528.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.again to NOT_GameOver" source="GKTask.loop.again" target="NOT_GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15488.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="15488.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="3050.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="3047.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="GKTask.after.loop to GKTask.call.GKStop" source="GKTask.after.loop" target="GKTask.call.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12608.0" y="4475.0" curvePoint="false"/>
 <arcpath id="001" x="12608.0" y="4506.0" curvePoint="false"/>
 <arcpath id="002" x="12608.0" y="4562.0" curvePoint="false"/>
 <arcpath id="003" x="12608.0" y="4585.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKStop to task.GKStop" source="GKTask.call.GKStop" target="task.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12608.0" y="4585.0" curvePoint="false"/>
 <arcpath id="001" x="12605.0" y="4616.0" curvePoint="false"/>
 <arcpath id="002" x="12468.0" y="4672.0" curvePoint="false"/>
 <arcpath id="003" x="12468.0" y="4695.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKStop to GKStop.begin" source="GKTask.call.GKStop" target="GKStop.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12608.0" y="4585.0" curvePoint="false"/>
 <arcpath id="001" x="12611.0" y="4616.0" curvePoint="false"/>
 <arcpath id="002" x="12648.0" y="4672.0" curvePoint="false"/>
 <arcpath id="003" x="12648.0" y="4695.0" curvePoint="false"/>
</arc>
<arc id="GKStop.begin to GKStop.start.StopGK" source="GKStop.begin" target="GKStop.start.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12648.0" y="4695.0" curvePoint="false"/>
 <arcpath id="001" x="12648.0" y="4726.0" curvePoint="false"/>
 <arcpath id="002" x="12648.0" y="4782.0" curvePoint="false"/>
 <arcpath id="003" x="12648.0" y="4805.0" curvePoint="false"/>
</arc>
<arc id="GKStop.start.StopGK to action.StopGK" source="GKStop.start.StopGK" target="action.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12648.0" y="4805.0" curvePoint="false"/>
 <arcpath id="001" x="12651.0" y="4836.0" curvePoint="false"/>
 <arcpath id="002" x="12708.0" y="4892.0" curvePoint="false"/>
 <arcpath id="003" x="12708.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="GKStop.start.StopGK to GKStop.StopGK.running" source="GKStop.start.StopGK" target="GKStop.StopGK.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12648.0" y="4805.0" curvePoint="false"/>
 <arcpath id="001" x="12645.0" y="4836.0" curvePoint="false"/>
 <arcpath id="002" x="12508.0" y="4892.0" curvePoint="false"/>
 <arcpath id="003" x="12508.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="action.StopGK to GKStop.stop.StopGK" source="action.StopGK" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12708.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="12711.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="12651.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="12648.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="GKStop.StopGK.running to GKStop.stop.StopGK" source="GKStop.StopGK.running" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12508.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="12508.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="12645.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="12648.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="GKStopped to GKStop.stop.StopGK" source="GKStopped" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="243.0" y="5135.0" curvePoint="false"/>
 <arcpath id="001" x="249.0" y="5112.0" curvePoint="false"/>
 <arcpath id="002" x="12645.0" y="5056.0" curvePoint="false"/>
 <arcpath id="003" x="12648.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="GKStop.stop.StopGK to GKStop.end" source="GKStop.stop.StopGK" target="GKStop.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12648.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="12651.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="12630.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="12630.0" y="5166.0" curvePoint="false"/>
 <arcpath id="004" x="12648.0" y="5222.0" curvePoint="false"/>
 <arcpath id="005" x="12648.0" y="5245.0" curvePoint="false"/>
</arc>
<arc id="GKStop.stop.StopGK to GKStopped" source="GKStop.stop.StopGK" target="GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12648.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="12645.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="249.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="243.0" y="5135.0" curvePoint="false"/>
</arc>
<arc id="GKStop.end to GKStop.finish" source="GKStop.end" target="GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12648.0" y="5245.0" curvePoint="false"/>
 <arcpath id="001" x="12648.0" y="5276.0" curvePoint="false"/>
 <arcpath id="002" x="12611.0" y="5332.0" curvePoint="false"/>
 <arcpath id="003" x="12608.0" y="5355.0" curvePoint="false"/>
</arc>
<arc id="task.GKStop to GKStop.finish" source="task.GKStop" target="GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12468.0" y="4695.0" curvePoint="false"/>
 <arcpath id="001" x="12468.0" y="4726.0" curvePoint="false"/>
 <arcpath id="002" x="12450.0" y="4782.0" curvePoint="false"/>
 <arcpath id="003" x="12450.0" y="4836.0" curvePoint="false"/>
 <arcpath id="004" x="12450.0" y="4892.0" curvePoint="false"/>
 <arcpath id="005" x="12450.0" y="4946.0" curvePoint="false"/>
 <arcpath id="006" x="12450.0" y="5002.0" curvePoint="false"/>
 <arcpath id="007" x="12450.0" y="5056.0" curvePoint="false"/>
 <arcpath id="008" x="12450.0" y="5112.0" curvePoint="false"/>
 <arcpath id="009" x="12450.0" y="5166.0" curvePoint="false"/>
 <arcpath id="010" x="12450.0" y="5222.0" curvePoint="false"/>
 <arcpath id="011" x="12450.0" y="5276.0" curvePoint="false"/>
 <arcpath id="012" x="12605.0" y="5332.0" curvePoint="false"/>
 <arcpath id="013" x="12608.0" y="5355.0" curvePoint="false"/>
</arc>
<arc id="GKStop.finish to GKTask.end" source="GKStop.finish" target="GKTask.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12608.0" y="5355.0" curvePoint="false"/>
 <arcpath id="001" x="12608.0" y="5386.0" curvePoint="false"/>
 <arcpath id="002" x="12608.0" y="5442.0" curvePoint="false"/>
 <arcpath id="003" x="12608.0" y="5465.0" curvePoint="false"/>
</arc>
<arc id="GKTask.end to GKTask.finish" source="GKTask.end" target="GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12608.0" y="5465.0" curvePoint="false"/>
 <arcpath id="001" x="12608.0" y="5496.0" curvePoint="false"/>
 <arcpath id="002" x="12431.0" y="5552.0" curvePoint="false"/>
 <arcpath id="003" x="12428.0" y="5575.0" curvePoint="false"/>
</arc>
<arc id="task.GKTask to GKTask.finish" source="task.GKTask" target="GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12428.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="12428.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="12410.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="12410.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="12410.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="12410.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="12410.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="12410.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="12410.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="12410.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="12410.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="12410.0" y="656.0" curvePoint="false"/>
 <arcpath id="012" x="12410.0" y="712.0" curvePoint="false"/>
 <arcpath id="013" x="12410.0" y="766.0" curvePoint="false"/>
 <arcpath id="014" x="12410.0" y="822.0" curvePoint="false"/>
 <arcpath id="015" x="12410.0" y="876.0" curvePoint="false"/>
 <arcpath id="016" x="12410.0" y="932.0" curvePoint="false"/>
 <arcpath id="017" x="12410.0" y="986.0" curvePoint="false"/>
 <arcpath id="018" x="12410.0" y="1042.0" curvePoint="false"/>
 <arcpath id="019" x="12410.0" y="1096.0" curvePoint="false"/>
 <arcpath id="020" x="12410.0" y="1152.0" curvePoint="false"/>
 <arcpath id="021" x="12410.0" y="1206.0" curvePoint="false"/>
 <arcpath id="022" x="12410.0" y="1262.0" curvePoint="false"/>
 <arcpath id="023" x="12410.0" y="1316.0" curvePoint="false"/>
 <arcpath id="024" x="12410.0" y="1372.0" curvePoint="false"/>
 <arcpath id="025" x="12410.0" y="1426.0" curvePoint="false"/>
 <arcpath id="026" x="12410.0" y="1482.0" curvePoint="false"/>
 <arcpath id="027" x="12410.0" y="1536.0" curvePoint="false"/>
 <arcpath id="028" x="12410.0" y="1592.0" curvePoint="false"/>
 <arcpath id="029" x="12410.0" y="1646.0" curvePoint="false"/>
 <arcpath id="030" x="12410.0" y="1702.0" curvePoint="false"/>
 <arcpath id="031" x="12410.0" y="1756.0" curvePoint="false"/>
 <arcpath id="032" x="12410.0" y="1812.0" curvePoint="false"/>
 <arcpath id="033" x="12410.0" y="1866.0" curvePoint="false"/>
 <arcpath id="034" x="12410.0" y="1922.0" curvePoint="false"/>
 <arcpath id="035" x="12410.0" y="1976.0" curvePoint="false"/>
 <arcpath id="036" x="12410.0" y="2032.0" curvePoint="false"/>
 <arcpath id="037" x="12410.0" y="2086.0" curvePoint="false"/>
 <arcpath id="038" x="12410.0" y="2142.0" curvePoint="false"/>
 <arcpath id="039" x="12410.0" y="2196.0" curvePoint="false"/>
 <arcpath id="040" x="12410.0" y="2252.0" curvePoint="false"/>
 <arcpath id="041" x="12410.0" y="2306.0" curvePoint="false"/>
 <arcpath id="042" x="12410.0" y="2362.0" curvePoint="false"/>
 <arcpath id="043" x="12410.0" y="2416.0" curvePoint="false"/>
 <arcpath id="044" x="12410.0" y="2472.0" curvePoint="false"/>
 <arcpath id="045" x="12410.0" y="2526.0" curvePoint="false"/>
 <arcpath id="046" x="12410.0" y="2582.0" curvePoint="false"/>
 <arcpath id="047" x="12410.0" y="2636.0" curvePoint="false"/>
 <arcpath id="048" x="12410.0" y="2692.0" curvePoint="false"/>
 <arcpath id="049" x="12410.0" y="2746.0" curvePoint="false"/>
 <arcpath id="050" x="12410.0" y="2802.0" curvePoint="false"/>
 <arcpath id="051" x="12410.0" y="2856.0" curvePoint="false"/>
 <arcpath id="052" x="12410.0" y="2912.0" curvePoint="false"/>
 <arcpath id="053" x="12410.0" y="2966.0" curvePoint="false"/>
 <arcpath id="054" x="12410.0" y="3022.0" curvePoint="false"/>
 <arcpath id="055" x="12410.0" y="3076.0" curvePoint="false"/>
 <arcpath id="056" x="12410.0" y="3132.0" curvePoint="false"/>
 <arcpath id="057" x="12410.0" y="3186.0" curvePoint="false"/>
 <arcpath id="058" x="12410.0" y="3242.0" curvePoint="false"/>
 <arcpath id="059" x="12410.0" y="3296.0" curvePoint="false"/>
 <arcpath id="060" x="12410.0" y="3352.0" curvePoint="false"/>
 <arcpath id="061" x="12410.0" y="3406.0" curvePoint="false"/>
 <arcpath id="062" x="12410.0" y="3462.0" curvePoint="false"/>
 <arcpath id="063" x="12410.0" y="3516.0" curvePoint="false"/>
 <arcpath id="064" x="12410.0" y="3572.0" curvePoint="false"/>
 <arcpath id="065" x="12410.0" y="3626.0" curvePoint="false"/>
 <arcpath id="066" x="12410.0" y="3682.0" curvePoint="false"/>
 <arcpath id="067" x="12410.0" y="3736.0" curvePoint="false"/>
 <arcpath id="068" x="12410.0" y="3792.0" curvePoint="false"/>
 <arcpath id="069" x="12410.0" y="3846.0" curvePoint="false"/>
 <arcpath id="070" x="12410.0" y="3902.0" curvePoint="false"/>
 <arcpath id="071" x="12410.0" y="3956.0" curvePoint="false"/>
 <arcpath id="072" x="12410.0" y="4012.0" curvePoint="false"/>
 <arcpath id="073" x="12410.0" y="4066.0" curvePoint="false"/>
 <arcpath id="074" x="12410.0" y="4122.0" curvePoint="false"/>
 <arcpath id="075" x="12410.0" y="4176.0" curvePoint="false"/>
 <arcpath id="076" x="12410.0" y="4232.0" curvePoint="false"/>
 <arcpath id="077" x="12410.0" y="4286.0" curvePoint="false"/>
 <arcpath id="078" x="12410.0" y="4342.0" curvePoint="false"/>
 <arcpath id="079" x="12410.0" y="4396.0" curvePoint="false"/>
 <arcpath id="080" x="12410.0" y="4452.0" curvePoint="false"/>
 <arcpath id="081" x="12410.0" y="4506.0" curvePoint="false"/>
 <arcpath id="082" x="12410.0" y="4562.0" curvePoint="false"/>
 <arcpath id="083" x="12410.0" y="4616.0" curvePoint="false"/>
 <arcpath id="084" x="12410.0" y="4672.0" curvePoint="false"/>
 <arcpath id="085" x="12410.0" y="4726.0" curvePoint="false"/>
 <arcpath id="086" x="12410.0" y="4782.0" curvePoint="false"/>
 <arcpath id="087" x="12410.0" y="4836.0" curvePoint="false"/>
 <arcpath id="088" x="12410.0" y="4892.0" curvePoint="false"/>
 <arcpath id="089" x="12410.0" y="4946.0" curvePoint="false"/>
 <arcpath id="090" x="12410.0" y="5002.0" curvePoint="false"/>
 <arcpath id="091" x="12410.0" y="5056.0" curvePoint="false"/>
 <arcpath id="092" x="12410.0" y="5112.0" curvePoint="false"/>
 <arcpath id="093" x="12410.0" y="5166.0" curvePoint="false"/>
 <arcpath id="094" x="12410.0" y="5222.0" curvePoint="false"/>
 <arcpath id="095" x="12410.0" y="5276.0" curvePoint="false"/>
 <arcpath id="096" x="12410.0" y="5332.0" curvePoint="false"/>
 <arcpath id="097" x="12410.0" y="5386.0" curvePoint="false"/>
 <arcpath id="098" x="12410.0" y="5442.0" curvePoint="false"/>
 <arcpath id="099" x="12410.0" y="5496.0" curvePoint="false"/>
 <arcpath id="100" x="12425.0" y="5552.0" curvePoint="false"/>
 <arcpath id="101" x="12428.0" y="5575.0" curvePoint="false"/>
</arc>
<arc id="GKTask.finish to plan.done" source="GKTask.finish" target="plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12428.0" y="5575.0" curvePoint="false"/>
 <arcpath id="001" x="12428.0" y="5606.0" curvePoint="false"/>
 <arcpath id="002" x="12428.0" y="5662.0" curvePoint="false"/>
 <arcpath id="003" x="12428.0" y="5685.0" curvePoint="false"/>
</arc>
</net>
</pnml>
